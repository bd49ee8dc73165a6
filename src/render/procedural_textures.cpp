#include "render/procedural_textures.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace buoysim {

namespace {

// A lattice value in [0, 1] from integer coordinates (a fixed integer hash: the same
// textures on every run and platform).
float latticeValue(int x, int y, int octave) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 0x8da6b343u ^ static_cast<std::uint32_t>(y) * 0xd8163841u ^
                    static_cast<std::uint32_t>(octave) * 0xcb1ab31fu;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return static_cast<float>(h & 0xffffu) / 65535.0f;
}

// Value noise of period `cells` over the unit square, smooth (quintic) between lattice points.
float tiledNoise(float u, float v, int cells, int octave) {
  const float x = u * static_cast<float>(cells), y = v * static_cast<float>(cells);
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const float fx = x - static_cast<float>(x0), fy = y - static_cast<float>(y0);
  const auto smooth = [](float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); };
  const auto at = [cells, octave](int i, int j) {
    return latticeValue(((i % cells) + cells) % cells, ((j % cells) + cells) % cells, octave);
  };
  const float sx = smooth(fx), sy = smooth(fy);
  const float bottom = at(x0, y0) + (at(x0 + 1, y0) - at(x0, y0)) * sx;
  const float top = at(x0, y0 + 1) + (at(x0 + 1, y0 + 1) - at(x0, y0 + 1)) * sx;
  return bottom + (top - bottom) * sy;
}

// Distance from (u, v) to the nearest of one jittered point per cell of a `cells` x `cells`
// lattice over the unit square, tiled, in cell widths (Worley's cellular noise, F1).
float tiledCells(float u, float v, int cells, int octave) {
  const float x = u * static_cast<float>(cells), y = v * static_cast<float>(cells);
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  float nearest = 2.0f;
  for (int dj = -1; dj <= 1; ++dj) {
    for (int di = -1; di <= 1; ++di) {
      const int i = ((x0 + di) % cells + cells) % cells, j = ((y0 + dj) % cells + cells) % cells;
      const float px = static_cast<float>(x0 + di) + latticeValue(i, j, octave);
      const float py = static_cast<float>(y0 + dj) + latticeValue(i, j, octave + 1);
      nearest = std::min(nearest, std::hypot(px - x, py - y));
    }
  }
  return nearest;
}

}  // namespace

std::vector<std::uint8_t> foamTexture(int size) {
  const auto n = static_cast<std::size_t>(size);
  std::vector<float> value(n * n);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      const float u = (static_cast<float>(i) + 0.5f) / static_cast<float>(size);
      const float v = (static_cast<float>(j) + 0.5f) / static_cast<float>(size);
      // Patches (value noise, 3 m down to 0.2 m on a 24 m tile), laced with the rims of
      // bubbles (cells some 0.4 m across: foam is thinnest in their middles).
      float patches = 0.0f, weight = 0.4f;
      for (int octave = 0; octave < 5; ++octave, weight *= 0.7f) patches += weight * tiledNoise(u, v, 8 << octave, 21 + octave);
      const float bubbles = tiledCells(u, v, 60, 30);
      value[j * n + i] = 0.7f * patches + 0.3f * (1.0f - bubbles);
    }
  }
  // Ranks, so that a fraction c of the texels lies below c.
  std::vector<std::size_t> order(n * n);
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&value](std::size_t a, std::size_t b) {
    return value[a] < value[b] || (value[a] == value[b] && a < b);
  });
  std::vector<std::uint8_t> texels(n * n);
  for (std::size_t rank = 0; rank < order.size(); ++rank)
    texels[order[rank]] = static_cast<std::uint8_t>((255 * rank + order.size() / 2) / (order.size() - 1));
  return texels;
}

std::vector<std::uint8_t> seabedTexture(int size) {
  std::vector<std::uint8_t> texels(static_cast<std::size_t>(size) * static_cast<std::size_t>(size));
  constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;
  constexpr int kRipples = 20;  // per tile: 1.6 m apart on a 32 m tile
  for (int j = 0; j < size; ++j) {
    for (int i = 0; i < size; ++i) {
      const float u = (static_cast<float>(i) + 0.5f) / static_cast<float>(size);
      const float v = (static_cast<float>(j) + 0.5f) / static_cast<float>(size);
      // Patches: a few octaves, coarse first.
      float patches = 0.0f, weight = 0.5f;
      for (int octave = 0; octave < 4; ++octave, weight *= 0.5f) {
        patches += weight * tiledNoise(u, v, 4 << octave, octave);
      }
      // Ripple crests across the tile (a whole number along each side, so that it tiles),
      // bent by a coarse noise and faded where the patches say the bed is coarser.
      const float bend = tiledNoise(u, v, 3, 7) - 0.5f;
      const float phase = kTwoPi * (static_cast<float>(kRipples) * u + 2.0f * bend + v);
      // Ripple marks are asymmetric: a long gentle stoss side, a short steep lee.
      const float ripple = std::pow(0.5f + 0.5f * std::sin(phase), 3.0f);
      const float rippled = std::clamp(1.6f * (patches - 0.35f), 0.0f, 1.0f);
      const float brightness = 0.55f + 0.45f * patches + 0.22f * rippled * (ripple - 0.3f);
      texels[static_cast<std::size_t>(j) * static_cast<std::size_t>(size) + static_cast<std::size_t>(i)] =
          static_cast<std::uint8_t>(std::lround(255.0f * std::clamp(brightness, 0.0f, 1.0f) * 0.9f));
    }
  }
  return texels;
}

std::vector<float> rippleSlopes(int size, float rmsSlope) {
  // Wave vectors whole numbers of cycles across the tile (so that it tiles), from 2 to 20
  // (4 m to 0.4 m), within +-70 degrees of +x; amplitudes fall as k^-1.5, so the slopes
  // of the short ones weigh a little less and the texture is not all fine grain.
  struct Component {
    float kx, ky, amplitude, phase;
  };
  constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;
  std::vector<Component> components;
  for (int index = 0; components.size() < 40; ++index) {
    const float k = 2.0f + 18.0f * latticeValue(index, 0, 11);
    const float direction = (latticeValue(index, 1, 11) - 0.5f) * 2.45f;
    const int kx = static_cast<int>(std::lround(k * std::cos(direction)));
    const int ky = static_cast<int>(std::lround(k * std::sin(direction)));
    if (kx == 0 && ky == 0) continue;
    const float length = std::hypot(static_cast<float>(kx), static_cast<float>(ky));
    components.push_back({kTwoPi * static_cast<float>(kx), kTwoPi * static_cast<float>(ky),
                          std::pow(length, -1.5f), kTwoPi * latticeValue(index, 2, 11)});
  }
  const auto n = static_cast<std::size_t>(size);
  std::vector<float> slopes(2 * n * n);
  double sumSquares = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      const float u = static_cast<float>(i) / static_cast<float>(size), v = static_cast<float>(j) / static_cast<float>(size);
      float sx = 0.0f, sy = 0.0f;
      for (const Component& c : components) {
        const float slope = c.amplitude * std::cos(c.kx * u + c.ky * v + c.phase);
        sx += c.kx * slope;
        sy += c.ky * slope;
      }
      slopes[2 * (j * n + i)] = sx;
      slopes[2 * (j * n + i) + 1] = sy;
      sumSquares += static_cast<double>(sx * sx + sy * sy);
    }
  }
  const auto scale = static_cast<float>(rmsSlope / std::sqrt(sumSquares / static_cast<double>(n * n)));
  for (float& slope : slopes) slope *= scale;
  return slopes;
}

}  // namespace buoysim
