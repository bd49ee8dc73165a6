// An 8-bit RGBA picture, rows top to bottom, tightly packed: what the renderer produces
// and every writer consumes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace buoysim {

struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 4 bytes

  RgbaImage() = default;
  RgbaImage(int widthPx, int heightPx)
      : width(widthPx), height(heightPx), pixels(static_cast<std::size_t>(widthPx) * heightPx * 4) {}

  std::size_t rowBytes() const { return static_cast<std::size_t>(width) * 4; }
  const std::uint8_t* pixel(int x, int y) const { return pixels.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
};

}  // namespace buoysim
