// The one exception type of the renderer: context, shader, framebuffer and font failures.
#pragma once

#include <stdexcept>
#include <string>

namespace buoysim {

class RenderError : public std::runtime_error {
 public:
  explicit RenderError(const std::string& message) : std::runtime_error(message) {}
};

// Throws RenderError naming `what` if the GL error flag is set (and clears it).
void throwOnGlError(const char* what);

}  // namespace buoysim
