#include "render/colormap.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace buoysim {

namespace {

// matplotlib's viridis sampled at s = 0, 1/8, ..., 1.
constexpr std::array<std::array<float, 3>, 9> kViridis = {{{0.267004f, 0.004874f, 0.329415f},
                                                           {0.282623f, 0.140926f, 0.457517f},
                                                           {0.229739f, 0.322361f, 0.545706f},
                                                           {0.172719f, 0.448791f, 0.557885f},
                                                           {0.127568f, 0.566949f, 0.550556f},
                                                           {0.157851f, 0.683765f, 0.501686f},
                                                           {0.369214f, 0.788888f, 0.382914f},
                                                           {0.678489f, 0.863742f, 0.189503f},
                                                           {0.993248f, 0.906157f, 0.143936f}}};

double niceStep(double range, int targetCount) {
  const double raw = range / std::max(targetCount, 1);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double factor : {1.0, 2.0, 5.0}) {
    if (factor * decade >= raw) return factor * decade;
  }
  return 10.0 * decade;
}

}  // namespace

Eigen::Vector3f viridis(double s) {
  const double position = std::clamp(s, 0.0, 1.0) * static_cast<double>(kViridis.size() - 1);
  const auto lower = std::min(static_cast<std::size_t>(position), kViridis.size() - 2);
  const auto fraction = static_cast<float>(position - static_cast<double>(lower));
  const auto& a = kViridis[lower];
  const auto& b = kViridis[lower + 1];
  return {a[0] + fraction * (b[0] - a[0]), a[1] + fraction * (b[1] - a[1]), a[2] + fraction * (b[2] - a[2])};
}

double TensionScale::normalised(double tension_N) const {
  if (max_N <= min_N) return 0.0;
  return std::clamp((tension_N - min_N) / (max_N - min_N), 0.0, 1.0);
}

std::vector<double> TensionScale::ticks_N(int targetCount) const {
  std::vector<double> ticks;
  if (max_N <= min_N) return ticks;
  const double step = niceStep(max_N - min_N, targetCount);
  for (double tick = std::ceil(min_N / step - 1e-9) * step; tick <= max_N * (1.0 + 1e-9); tick += step) {
    ticks.push_back(std::abs(tick) < 1e-9 * step ? 0.0 : tick);
  }
  return ticks;
}

TensionScale TensionScale::automatic(double referenceMaxTension_N) {
  const double target = std::max(1.5 * referenceMaxTension_N, 10.0);
  const double step = niceStep(target, 5);
  return {0.0, std::ceil(target / step) * step};
}

}  // namespace buoysim
