#include "render/colormap.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/round_numbers.hpp"
#include "colour/viridis.hpp"

namespace buoysim {

namespace {

double niceStep(double range, int targetCount) { return roundNumberAtLeast(range / std::max(targetCount, 1)); }

}  // namespace

Eigen::Vector3f viridis(double s) {
  const RgbUnit c = viridisRgbUnit(s);
  return {c[0], c[1], c[2]};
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

TensionScale TensionScale::covering(double largestTension_N) {
  constexpr double kSmallestTop_N = 10.0;
  return {0.0, roundNumberAtLeast(std::max(largestTension_N, kSmallestTop_N), true)};
}

}  // namespace buoysim
