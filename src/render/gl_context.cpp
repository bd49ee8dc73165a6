#include "render/gl_context.hpp"

#include <GL/osmesa.h>
#include <fmt/core.h>

#include "render/gl.hpp"
#include "render/render_error.hpp"

namespace buoysim {

void throwOnGlError(const char* what) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    throw RenderError(fmt::format("OpenGL error 0x{:04x} in {}", error, what));
  }
}

GlContext::GlContext() {
  // Asking for 3.3 core returns the highest core version llvmpipe offers (4.5 on Mesa 22).
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context_ == nullptr) {
    throw RenderError("OSMesa could not create an OpenGL 3.3 core context (is libOSMesa's llvmpipe available?)");
  }
  try {
    makeCurrent();
  } catch (...) {
    OSMesaDestroyContext(context_);
    throw;
  }
  const auto glString = [](GLenum name) {
    const auto* text = reinterpret_cast<const char*>(glGetString(name));
    return std::string(text != nullptr ? text : "?");
  };
  version_ = glString(GL_VERSION);
  renderer_ = glString(GL_RENDERER);
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples_);
  throwOnGlError("context creation");
}

GlContext::~GlContext() { OSMesaDestroyContext(context_); }

void GlContext::makeCurrent() {
  if (OSMesaGetCurrentContext() == context_) return;
  if (!OSMesaMakeCurrent(context_, clientPixel_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
    throw RenderError("OSMesaMakeCurrent failed");
  }
}

}  // namespace buoysim
