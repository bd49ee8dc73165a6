// Where a frame is drawn: a framebuffer object with a colour and a depth renderbuffer,
// multisampled when asked, resolved into a single-sample one and read back to the CPU.
// With MSAA the full-screen background (sky and sea, smooth and nearly edge-free) is drawn
// single-sampled first and copied into every sample: on llvmpipe multisampled fragment
// work costs several times the single-sampled, and the background is most of the pixels.
#pragma once

#include "render/gl.hpp"
#include "video/rgba_image.hpp"

namespace buoysim {

class RenderTarget {
 public:
  // samples <= 1 draws single-sampled; otherwise MSAA with that many samples (llvmpipe: <= 4).
  RenderTarget(int width_px, int height_px, int samples);
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

  // Binds the target for the background (single-sampled when MSAA is on).
  void bindForBackground() const;
  // Copies the background into the multisampled buffer (nothing without MSAA), clears the
  // depth and binds the target for the anti-aliased foreground.
  void beginForeground() const;
  // Resolves the samples and copies the picture into `image` (rows flipped to top-down).
  void readInto(RgbaImage& image);

 private:
  int width_;
  int height_;
  int samples_;
  GLuint drawFramebuffer_ = 0;
  GLuint drawColour_ = 0;
  GLuint drawDepth_ = 0;
  GLuint resolveFramebuffer_ = 0;  // only with MSAA: the resolved picture, and the background
  GLuint resolveColour_ = 0;
  RgbaImage bottomUp_;  // glReadPixels' row order
};

}  // namespace buoysim
