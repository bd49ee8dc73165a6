// What the video loop draws with: anything that turns a Frame into a picture of a fixed
// size. The plain 3-D view (FrameRenderer) is one; the report layout (report/
// report_compositor.hpp) puts live plot panels beside it.
#pragma once

#include "core/frame.hpp"
#include "video/rgba_image.hpp"

namespace buoysim {

class FramePainter {
 public:
  virtual ~FramePainter() = default;
  // The picture of frame; it stays valid until the next call.
  virtual const RgbaImage& render(const Frame& frame) = 0;
  virtual int width() const = 0;
  virtual int height() const = 0;
};

}  // namespace buoysim
