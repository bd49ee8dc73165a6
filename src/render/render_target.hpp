// Where a frame is drawn: a framebuffer object with a colour and a depth renderbuffer,
// multisampled when asked, resolved into a single-sample one and read back to the CPU.
// With MSAA the full-screen background (sky and sea, smooth and nearly edge-free) is drawn
// single-sampled, and only the regions holding foreground objects are copied into the
// multisampled buffer, drawn anti-aliased and resolved back: on llvmpipe multisampled work
// (fragments, copies, resolve) costs several times the single-sampled, and the objects
// cover a small part of the picture. The overlay is drawn single-sampled at the end.
#pragma once

#include <span>

#include "render/gl.hpp"
#include "video/rgba_image.hpp"

namespace buoysim {

// A rectangle of pixels in GL's convention: from the bottom-left corner, x1 and y1 excluded.
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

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

  // Binds the single-sampled picture: for the background and, after endForeground, the overlay.
  void bindForBackground() const;
  // Copies the background's `regions` into the multisampled buffer, clears their depth and
  // binds it for the anti-aliased foreground (without MSAA: clears the depth only).
  void beginForeground(std::span<const PixelBox> regions) const;
  // Resolves the regions back into the picture and binds it (for the overlay).
  void endForeground(std::span<const PixelBox> regions) const;
  // Copies the picture into `image` (rows flipped to top-down).
  void readInto(RgbaImage& image);

 private:
  // Copies the colour of `regions` between framebuffers (replicating into, or resolving
  // from, the samples).
  void copyRegions(GLuint from, GLuint to, std::span<const PixelBox> regions) const;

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
