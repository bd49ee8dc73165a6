// The background's edge smoothing (smooth_edges.frag through SkylineSmoothing): a nearly
// level outline drawn without anti-aliasing, a staircase of flat runs and whole-pixel steps,
// comes out following the true, sloping line it was drawn from; water's fine texture of low
// contrast comes out as it went in.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "render/gl_context.hpp"
#include "render/render_target.hpp"
#include "render/shader_locator.hpp"
#include "render/skyline_smoothing.hpp"

namespace buoysim {
namespace {

constexpr int kWidth = 320, kHeight = 48;
constexpr int kUnit = 3;
const std::uint8_t kSky[3] = {215, 235, 250}, kSea[3] = {70, 100, 130};

// The true outline: the sea below y = 16 + x / 40 pixels (from the bottom, at pixel centres x + 0.5).
double outline_px(double x) { return 16.0 + x / 40.0; }

struct Picture {
  std::vector<std::uint8_t> rgba = std::vector<std::uint8_t>(4 * kWidth * kHeight);
  std::uint8_t* at(int x, int y) { return &rgba[static_cast<std::size_t>(4 * (y * kWidth + x))]; }
};

// Each pixel wholly sky or wholly sea, by whether its centre lies above the outline: how a
// mesh is drawn without multisampling.
Picture staircase() {
  Picture picture;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::uint8_t* colour = y + 0.5 < outline_px(x + 0.5) ? kSea : kSky;
      std::copy(colour, colour + 3, picture.at(x, y));
      picture.at(x, y)[3] = 255;
    }
  }
  return picture;
}

// The picture smoothed over all its rows, as the renderer smooths a band.
Picture smoothed(const Picture& input) {
  GlContext context;
  const RenderTarget target(kWidth, kHeight, 1, 1.0);
  glBindTexture(GL_TEXTURE_2D, target.backgroundTexture());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, input.rgba.data());
  SkylineSmoothing smoothing(findShaderDirectory());
  smoothing.smooth(target, {-1.0f, 1.0f}, kUnit);
  Picture output;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, output.rgba.data());
  return output;
}

// Per column, the height of the sea in it: its pixels' shares of sea colour (by the green
// channel, which differs most), summed; the outline's height sampled at the column.
std::vector<double> seaHeights(Picture& picture) {
  std::vector<double> heights(kWidth, 0.0);
  for (int x = 0; x < kWidth; ++x) {
    for (int y = 0; y < kHeight; ++y) {
      const double share = (kSky[1] - picture.at(x, y)[1]) / static_cast<double>(kSky[1] - kSea[1]);
      heights[static_cast<std::size_t>(x)] += std::clamp(share, 0.0, 1.0);
    }
  }
  return heights;
}

double rmsError(const std::vector<double>& heights) {
  double sum = 0.0;
  for (int x = 0; x < kWidth; ++x) sum += std::pow(heights[static_cast<std::size_t>(x)] - outline_px(x + 0.5), 2);
  return std::sqrt(sum / kWidth);
}

// The staircase's height is the true line's rounded: off by up to half a pixel, 0.29 r.m.s.
// Smoothed, it lies within a tenth of a pixel r.m.s. of the line and rises steadily: no
// step between two neighbouring columns is more than a quarter of a pixel.
TEST(SkylineSmoothing, ANearlyLevelStaircaseFollowsTheLineItWasDrawnFrom) {
  Picture raw = staircase();
  Picture result = smoothed(raw);
  const std::vector<double> before = seaHeights(raw), after = seaHeights(result);
  EXPECT_GT(rmsError(before), 0.25);
  EXPECT_LT(rmsError(after), 0.1) << "before: " << rmsError(before);
  double largestStep = 0.0;
  // Away from the picture's side edges, where a run's end is not found.
  for (int x = 48; x + 49 < kWidth; ++x) {
    largestStep = std::max(largestStep, std::abs(after[static_cast<std::size_t>(x + 1)] - after[static_cast<std::size_t>(x)]));
  }
  EXPECT_LT(largestStep, 0.2);
}

// Water's fine texture of low contrast (a few levels either way) holds no edge: every pixel
// comes out as it went in, where any blur would change it.
TEST(SkylineSmoothing, FineTextureOfLowContrastIsUnchanged) {
  Picture texture;
  std::uint32_t state = 12345u;
  const auto level = [&state](int mean) {
    state = state * 1664525u + 1013904223u;  // a linear congruential sequence
    return static_cast<std::uint8_t>(mean - 3 + static_cast<int>((state >> 24) % 7u));
  };
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      std::uint8_t* p = texture.at(x, y);
      p[0] = level(70);
      p[1] = level(100);
      p[2] = level(130);
      p[3] = 255;
    }
  }
  const Picture result = smoothed(texture);
  EXPECT_EQ(result.rgba, texture.rgba);
}

}  // namespace
}  // namespace buoysim
