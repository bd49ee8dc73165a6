// Tension to colour: a perceptually uniform, monotonically brightening map (viridis),
// and the fixed tension scale of a video (so a colour means the same tension throughout).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace buoysim {

// Viridis (colour/viridis.hpp) at s in [0, 1] (clamped), sRGB components in [0, 1].
Eigen::Vector3f viridis(double s);

struct TensionScale {
  double min_N = 0.0;
  double max_N = 1000.0;

  double normalised(double tension_N) const;  // 0 at min_N, 1 at max_N, clamped
  Eigen::Vector3f colour(double tension_N) const { return viridis(normalised(tension_N)); }
  // Round tick values (1, 2 or 5 x 10^k N) inside [min_N, max_N], about `targetCount` of them.
  std::vector<double> ticks_N(int targetCount = 5) const;

  // From 0 to the smallest round number (1, 2, 2.5 or 5 x 10^k N, roundNumberAtLeast) at or
  // above the largest tension to be shown, and at least 10 N (a slack line still gets a bar):
  // no tension drawn passes the top of the bar, and the bar's top is the next round number.
  static TensionScale covering(double largestTension_N);
};

}  // namespace buoysim
