// Where a frame is drawn: a framebuffer object with a colour and a depth renderbuffer,
// multisampled when asked, resolved into a single-sample one and read back to the CPU.
// The full-screen background (sky and sea: smooth, nearly edge-free, and per-fragment
// optics that llvmpipe pays dearly for) is drawn into a texture of a fraction of the size,
// its few edges (the horizon, crests against the sky) smoothed into a second one, which the
// caller draws scaled up into the picture (a textured quad: llvmpipe's scaled
// glBlitFramebuffer costs several times as much); only the regions holding foreground
// objects are then copied into the multisampled buffer, drawn anti-aliased and resolved back: on
// llvmpipe multisampled work (fragments, copies, resolve) costs several times the
// single-sampled, and the objects cover a small part of the picture. The overlay is drawn
// single-sampled at the end.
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
  // The background is drawn at backgroundScale of the size (at least 16 pixels).
  RenderTarget(int width_px, int height_px, int samples, double backgroundScale);
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

  // Binds the small background picture (with its viewport) and clears its depth: the sea's
  // relief hides itself (its crests the water behind them).
  void bindForBackground() const;
  // The background picture as drawn.
  GLuint backgroundTexture() const { return backgroundColour_; }
  // Binds (with the background's viewport) the background picture with its edges smoothed
  // (smooth_edges.frag draws it from backgroundTexture), to draw scaled up into the picture
  // (bound by bindPicture).
  void bindForSmoothing() const;
  GLuint smoothedBackgroundTexture() const { return smoothedColour_; }
  // Binds the full-size single-sampled picture.
  void bindPicture() const;
  // Copies the picture's `regions` into the multisampled buffer, clears their depth and
  // binds it for the anti-aliased foreground (without MSAA: clears the depth only).
  void beginForeground(std::span<const PixelBox> regions) const;
  // Resolves the regions back into the picture and binds it (for the overlay).
  void endForeground(std::span<const PixelBox> regions) const;
  int backgroundWidth() const { return backgroundWidth_; }
  int backgroundHeight() const { return backgroundHeight_; }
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
  int backgroundWidth_;
  int backgroundHeight_;
  GLuint backgroundFramebuffer_ = 0;
  GLuint backgroundColour_ = 0;  // a texture
  GLuint backgroundDepth_ = 0;
  GLuint smoothedFramebuffer_ = 0;
  GLuint smoothedColour_ = 0;  // a texture
  RgbaImage bottomUp_;  // glReadPixels' row order
};

}  // namespace buoysim
