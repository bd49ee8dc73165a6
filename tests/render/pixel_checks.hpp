// Pixel helpers for the renderer's tests.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stb_image_write.h>
#include <string>

#include "video/rgba_image.hpp"

namespace buoysim::test {

struct Rgb {
  double r, g, b;
  double luminance() const { return 0.2126 * r + 0.7152 * g + 0.0722 * b; }
};

inline Rgb pixelAt(const RgbaImage& image, double x, double y) {
  const int px = std::clamp(static_cast<int>(std::lround(x)), 0, image.width - 1);
  const int py = std::clamp(static_cast<int>(std::lround(y)), 0, image.height - 1);
  const std::uint8_t* p = image.pixel(px, py);
  return {static_cast<double>(p[0]), static_cast<double>(p[1]), static_cast<double>(p[2])};
}

inline double distance(const Rgb& a, const Rgb& b) {
  return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
}

// The first row from fromRow down to toRow (exclusive) at column x whose colour is unlike
// `dry`'s (the hull's above its waterline) by more than 60 in the sum of channels; -1 if none.
inline double firstRowUnlike(const RgbaImage& image, double x, double fromRow, double toRow, const Rgb& dry) {
  for (double row = fromRow; row < toRow; row += 1.0) {
    if (distance(pixelAt(image, x, row), dry) > 60.0) return row;
  }
  return -1.0;
}

inline Rgb toRgb(const Eigen::Vector3f& unit) { return {255.0 * unit.x(), 255.0 * unit.y(), 255.0 * unit.z()}; }

// Saves a test's picture under the temporary directory and returns its path, for the
// failure message: a failing pixel test is diagnosed by looking at the frame.
inline std::string savedForInspection(const RgbaImage& image, const std::string& name) {
  const auto path = std::filesystem::temp_directory_path() / ("buoysim_test_" + name + ".png");
  stbi_write_png(path.c_str(), image.width, image.height, 4, image.pixels.data(), static_cast<int>(image.rowBytes()));
  return path.string();
}

}  // namespace buoysim::test
