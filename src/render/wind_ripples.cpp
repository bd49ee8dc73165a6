#include "render/wind_ripples.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "render/procedural_textures.hpp"

namespace buoysim {

namespace {

// The copies' drift, tiles per second: some 1.3 and 1.1 m/s on an 8 m tile, across each other.
constexpr double kDriftX[2] = {0.16, -0.09};
constexpr double kDriftY[2] = {0.05, 0.11};

std::uint8_t code(float unit) { return static_cast<std::uint8_t>(std::lround(255.0f * std::clamp(unit, 0.0f, 1.0f))); }

}  // namespace

WindRipples::WindRipples(int size, float rmsSlope, float range)
    : size_(size), range_(range), tile_(rippleSlopes(size, rmsSlope / std::sqrt(2.0f))) {}

void WindRipples::at(double t_s, std::vector<std::vector<std::uint8_t>>& levels) const {
  const auto n = static_cast<std::size_t>(size_);
  // Level 0 in floats: the two copies, each shifted by a whole number of texels plus a
  // fraction that is the same for every texel (so one set of bilinear weights serves all).
  std::vector<float> sum(3 * n * n, 0.0f);
  for (int copy = 0; copy < 2; ++copy) {
    const double shiftX = kDriftX[copy] * t_s * static_cast<double>(n), shiftY = kDriftY[copy] * t_s * static_cast<double>(n);
    const double floorX = std::floor(shiftX), floorY = std::floor(shiftY);
    const auto fx = static_cast<float>(shiftX - floorX), fy = static_cast<float>(shiftY - floorY);
    const auto wrap = [n](double v) { return static_cast<std::size_t>(std::fmod(std::fmod(v, static_cast<double>(n)) + static_cast<double>(n), static_cast<double>(n))); };
    const std::size_t ox = wrap(floorX), oy = wrap(floorY);
    const float weights[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
    for (std::size_t j = 0; j < n; ++j) {
      for (std::size_t i = 0; i < n; ++i) {
        // The texel this one shows is (i, j) less the shift; the second copy is mirrored.
        const std::size_t i0 = (i + 2 * n - ox - 1) % n, j0 = (j + 2 * n - oy - 1) % n;
        float sx = 0.0f, sy = 0.0f;
        for (int corner = 0; corner < 4; ++corner) {
          const std::size_t a = (i0 + static_cast<std::size_t>(corner % 2 == 0 ? 1 : 0)) % n;
          const std::size_t b = (j0 + static_cast<std::size_t>(corner < 2 ? 1 : 0)) % n;
          const float* slope = copy == 0 ? &tile_[2 * (b * n + a)] : &tile_[2 * (a * n + b)];
          sx += weights[corner] * slope[copy == 0 ? 0 : 1];
          sy += weights[corner] * slope[copy == 0 ? 1 : 0];
        }
        sum[3 * (j * n + i)] += sx;
        sum[3 * (j * n + i) + 1] += sy;
      }
    }
  }
  for (std::size_t t = 0; t < n * n; ++t) {
    float* texel = &sum[3 * t];
    texel[0] = std::clamp(texel[0], -range_, range_);
    texel[1] = std::clamp(texel[1], -range_, range_);
    texel[2] = texel[0] * texel[0] + texel[1] * texel[1];
  }
  // The levels: box-filtered in floats, each coded.
  levels.clear();
  for (std::size_t side = n;; side /= 2) {
    std::vector<std::uint8_t>& bytes = levels.emplace_back(4 * side * side);
    for (std::size_t t = 0; t < side * side; ++t) {
      bytes[4 * t] = code(0.5f + 0.5f * sum[3 * t] / range_);
      bytes[4 * t + 1] = code(0.5f + 0.5f * sum[3 * t + 1] / range_);
      bytes[4 * t + 2] = 0;
      bytes[4 * t + 3] = code(sum[3 * t + 2] / (range_ * range_));
    }
    if (side == 1) break;
    const std::size_t half = side / 2;
    std::vector<float> coarser(3 * half * half);
    for (std::size_t j = 0; j < half; ++j) {
      for (std::size_t i = 0; i < half; ++i) {
        for (std::size_t c = 0; c < 3; ++c) {
          coarser[3 * (j * half + i) + c] =
              0.25f * (sum[3 * (2 * j * side + 2 * i) + c] + sum[3 * (2 * j * side + 2 * i + 1) + c] +
                       sum[3 * ((2 * j + 1) * side + 2 * i) + c] + sum[3 * ((2 * j + 1) * side + 2 * i + 1) + c]);
        }
      }
    }
    sum = std::move(coarser);
  }
}

}  // namespace buoysim
