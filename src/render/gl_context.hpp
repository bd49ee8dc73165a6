// A headless OpenGL core-profile context on OSMesa (llvmpipe). Rendering goes into
// framebuffer objects; OSMesa still needs a client buffer to make the context current,
// so a 1x1 one is kept (PLATFORM.md).
#pragma once

#include <array>
#include <string>

struct osmesa_context;

namespace buoysim {

class GlContext {
 public:
  // Creates and makes current an OpenGL >= 3.3 core context; throws RenderError.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context the calling thread's current one (several renderers may coexist).
  void makeCurrent();

  const std::string& version() const { return version_; }    // e.g. "4.5 (Core Profile) Mesa 22.3.6"
  const std::string& renderer() const { return renderer_; }  // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  int maxSamples() const { return maxSamples_; }

 private:
  osmesa_context* context_ = nullptr;
  std::array<unsigned char, 4> clientPixel_{};
  std::string version_;
  std::string renderer_;
  int maxSamples_ = 0;
};

}  // namespace buoysim
