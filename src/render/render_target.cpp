#include "render/render_target.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "render/render_error.hpp"

namespace buoysim {

namespace {

GLuint makeRenderbuffer(GLenum format, int samples, int width, int height) {
  GLuint renderbuffer = 0;
  glGenRenderbuffers(1, &renderbuffer);
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer);
  if (samples > 1) {
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  } else {
    glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  }
  return renderbuffer;
}

// A colour texture read bilinearly, clamped at its edges.
GLuint makeColourTexture(int width, int height) {
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return texture;
}

void checkComplete(const char* which) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw RenderError(fmt::format("{} framebuffer incomplete (status 0x{:04x})", which, status));
  }
}

}  // namespace

RenderTarget::RenderTarget(int width_px, int height_px, int samples, double backgroundScale)
    : width_(width_px),
      height_(height_px),
      samples_(samples > 1 ? samples : 1),
      backgroundWidth_(std::clamp(static_cast<int>(std::lround(backgroundScale * width_px)), std::min(16, width_px), width_px)),
      backgroundHeight_(std::clamp(static_cast<int>(std::lround(backgroundScale * height_px)), std::min(16, height_px), height_px)),
      bottomUp_(width_px, height_px) {
  if (width_px <= 0 || height_px <= 0) {
    throw RenderError(fmt::format("invalid render size {}x{}", width_px, height_px));
  }
  GLint maxSamples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  if (samples_ > maxSamples) {
    throw RenderError(fmt::format("{} MSAA samples requested; this OpenGL offers at most {}", samples_, maxSamples));
  }
  glGenFramebuffers(1, &drawFramebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, drawFramebuffer_);
  drawColour_ = makeRenderbuffer(GL_RGBA8, samples_, width_, height_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, drawColour_);
  drawDepth_ = makeRenderbuffer(GL_DEPTH_COMPONENT24, samples_, width_, height_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, drawDepth_);
  checkComplete("draw");
  if (samples_ > 1) {
    glGenFramebuffers(1, &resolveFramebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, resolveFramebuffer_);
    resolveColour_ = makeRenderbuffer(GL_RGBA8, 1, width_, height_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolveColour_);
    checkComplete("resolve");
  }
  glGenFramebuffers(1, &backgroundFramebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, backgroundFramebuffer_);
  backgroundColour_ = makeColourTexture(backgroundWidth_, backgroundHeight_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, backgroundColour_, 0);
  backgroundDepth_ = makeRenderbuffer(GL_DEPTH_COMPONENT24, 1, backgroundWidth_, backgroundHeight_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, backgroundDepth_);
  checkComplete("background");
  glGenFramebuffers(1, &smoothedFramebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, smoothedFramebuffer_);
  smoothedColour_ = makeColourTexture(backgroundWidth_, backgroundHeight_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, smoothedColour_, 0);
  checkComplete("smoothed background");
  throwOnGlError("render target creation");
}

RenderTarget::~RenderTarget() {
  const GLuint framebuffers[] = {drawFramebuffer_, resolveFramebuffer_, backgroundFramebuffer_, smoothedFramebuffer_};
  const GLuint renderbuffers[] = {drawColour_, drawDepth_, resolveColour_, backgroundDepth_};
  const GLuint textures[] = {backgroundColour_, smoothedColour_};
  glDeleteFramebuffers(4, framebuffers);
  glDeleteRenderbuffers(4, renderbuffers);
  glDeleteTextures(2, textures);
}

void RenderTarget::bindForBackground() const {
  glBindFramebuffer(GL_FRAMEBUFFER, backgroundFramebuffer_);
  glViewport(0, 0, backgroundWidth_, backgroundHeight_);
  glDepthMask(GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);
}

void RenderTarget::bindForSmoothing() const {
  glBindFramebuffer(GL_FRAMEBUFFER, smoothedFramebuffer_);
  glViewport(0, 0, backgroundWidth_, backgroundHeight_);
}

void RenderTarget::bindPicture() const {
  glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? resolveFramebuffer_ : drawFramebuffer_);
  glViewport(0, 0, width_, height_);
}

void RenderTarget::beginForeground(std::span<const PixelBox> regions) const {
  if (samples_ > 1) {
    copyRegions(resolveFramebuffer_, drawFramebuffer_, regions);
    glBindFramebuffer(GL_FRAMEBUFFER, drawFramebuffer_);
    glEnable(GL_SCISSOR_TEST);
    for (const PixelBox& box : regions) {
      glScissor(box.x0, box.y0, box.x1 - box.x0, box.y1 - box.y0);
      glClear(GL_DEPTH_BUFFER_BIT);
    }
    glDisable(GL_SCISSOR_TEST);
  } else {
    glBindFramebuffer(GL_FRAMEBUFFER, drawFramebuffer_);
    glClear(GL_DEPTH_BUFFER_BIT);
  }
  glViewport(0, 0, width_, height_);
}

void RenderTarget::endForeground(std::span<const PixelBox> regions) const {
  if (samples_ > 1) copyRegions(drawFramebuffer_, resolveFramebuffer_, regions);
  bindPicture();
}

void RenderTarget::copyRegions(GLuint from, GLuint to, std::span<const PixelBox> regions) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
  for (const PixelBox& box : regions) {
    glBlitFramebuffer(box.x0, box.y0, box.x1, box.y1, box.x0, box.y0, box.x1, box.y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
}

void RenderTarget::readInto(RgbaImage& image) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, samples_ > 1 ? resolveFramebuffer_ : drawFramebuffer_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp_.pixels.data());
  throwOnGlError("frame readback");
  if (image.width != width_ || image.height != height_) image = RgbaImage(width_, height_);
  const std::size_t rowBytes = image.rowBytes();
  for (int row = 0; row < height_; ++row) {
    std::memcpy(image.pixels.data() + rowBytes * row, bottomUp_.pixels.data() + rowBytes * (height_ - 1 - row),
                rowBytes);
  }
}

}  // namespace buoysim
