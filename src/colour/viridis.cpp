#include "colour/viridis.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace buoysim {

namespace {

template <typename Component>
using Stops = std::array<std::array<Component, 3>, 9>;

// matplotlib's viridis sampled at s = 0, 1/8, ..., 1.
constexpr Stops<float> kSamples = {{{0.267004f, 0.004874f, 0.329415f},
                                    {0.282623f, 0.140926f, 0.457517f},
                                    {0.229739f, 0.322361f, 0.545706f},
                                    {0.172719f, 0.448791f, 0.557885f},
                                    {0.127568f, 0.566949f, 0.550556f},
                                    {0.157851f, 0.683765f, 0.501686f},
                                    {0.369214f, 0.788888f, 0.382914f},
                                    {0.678489f, 0.863742f, 0.189503f},
                                    {0.993248f, 0.906157f, 0.143936f}}};

// The same samples rounded to 8 bits (#440154, #482475, ..., #FDE725).
constexpr Stops<double> kSamples255 = [] {
  Stops<double> rounded{};
  for (std::size_t i = 0; i < kSamples.size(); ++i) {
    for (std::size_t k = 0; k < 3; ++k) rounded[i][k] = static_cast<int>(kSamples[i][k] * 255.0 + 0.5);
  }
  return rounded;
}();

// Linear in s between neighbouring stops, computed in the stops' component type.
template <typename Component>
std::array<Component, 3> interpolate(const Stops<Component>& stops, double s) {
  const double clamped = std::isnan(s) ? 0.0 : std::clamp(s, 0.0, 1.0);
  const double position = clamped * static_cast<double>(stops.size() - 1);
  const std::size_t lower = std::min(static_cast<std::size_t>(position), stops.size() - 2);
  const auto fraction = static_cast<Component>(position - static_cast<double>(lower));
  const auto& a = stops[lower];
  const auto& b = stops[lower + 1];
  return {a[0] + fraction * (b[0] - a[0]), a[1] + fraction * (b[1] - a[1]), a[2] + fraction * (b[2] - a[2])};
}

}  // namespace

RgbUnit viridisRgbUnit(double s) { return interpolate(kSamples, s); }

Rgb255 viridisRgb255(double s) {
  const std::array<double, 3> c = interpolate(kSamples255, s);
  return {static_cast<int>(std::lround(c[0])), static_cast<int>(std::lround(c[1])),
          static_cast<int>(std::lround(c[2]))};
}

}  // namespace buoysim
