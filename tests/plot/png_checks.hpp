// Figures' pixels read back for the figure tests: a PNG as RGB, masks of colours, the
// bounding box of the largest blob and the centroid of what one image has and another not.
#pragma once

#include <stb_image.h>

#include <algorithm>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <vector>

#include "plot/figure_style.hpp"

namespace buoysim::test {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};

inline Image readPng(const std::filesystem::path& path) {
  Image image;
  int channels = 0;
  unsigned char* pixels = stbi_load(path.c_str(), &image.width, &image.height, &channels, 3);
  if (pixels == nullptr) return image;
  image.rgb.assign(pixels, pixels + 3 * image.width * image.height);
  stbi_image_free(pixels);
  return image;
}

template <typename Predicate>
inline std::vector<bool> maskWhere(const Image& image, Predicate pixelMatches) {
  std::vector<bool> mask(static_cast<std::size_t>(image.width * image.height));
  for (std::size_t p = 0; p < mask.size(); ++p) {
    const unsigned char* c = &image.rgb[3 * p];
    mask[p] = pixelMatches(int{c[0]}, int{c[1]}, int{c[2]});
  }
  return mask;
}

// Pixels within a small distance of the colour (anti-aliased edges are left out).
inline std::vector<bool> maskOf(const Image& image, const Rgb& colour, int tolerance = 60) {
  return maskWhere(image, [&colour, tolerance](int r, int g, int b) {
    return std::abs(r - colour.r) + std::abs(g - colour.g) + std::abs(b - colour.b) < tolerance;
  });
}

struct Box {
  int x0 = 0, x1 = -1, y0 = 0, y1 = -1;
  std::size_t pixels = 0;
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
};

// The bounding box of the largest 8-connected set of masked pixels.
inline Box largestComponent(const Image& image, std::vector<bool> mask) {
  Box best;
  for (int start = 0; start < image.width * image.height; ++start) {
    if (!mask[static_cast<std::size_t>(start)]) continue;
    Box box{start % image.width, start % image.width, start / image.width, start / image.width, 0};
    std::deque<int> queue = {start};
    mask[static_cast<std::size_t>(start)] = false;
    while (!queue.empty()) {
      const int p = queue.front();
      queue.pop_front();
      const int x = p % image.width, y = p / image.width;
      box = {std::min(box.x0, x), std::max(box.x1, x), std::min(box.y0, y), std::max(box.y1, y),
             box.pixels + 1};
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= image.width || ny >= image.height) continue;
          const auto q = static_cast<std::size_t>(ny * image.width + nx);
          if (!mask[q]) continue;
          mask[q] = false;
          queue.push_back(static_cast<int>(q));
        }
      }
    }
    if (box.pixels > best.pixels) best = box;
  }
  return best;
}

struct Centroid {
  double x = 0.0, row = 0.0;  // row grows downward
  std::size_t pixels = 0;
};

// Of the pixels masked in a and not in b.
inline Centroid centroidOfDifference(const Image& image, const std::vector<bool>& a,
                                     const std::vector<bool>& b) {
  Centroid c;
  for (std::size_t p = 0; p < a.size(); ++p) {
    if (!a[p] || b[p]) continue;
    c.x += static_cast<double>(p % static_cast<std::size_t>(image.width));
    c.row += static_cast<double>(p / static_cast<std::size_t>(image.width));
    ++c.pixels;
  }
  if (c.pixels > 0) {
    c.x /= static_cast<double>(c.pixels);
    c.row /= static_cast<double>(c.pixels);
  }
  return c;
}

}  // namespace buoysim::test
