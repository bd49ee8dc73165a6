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

  // From 0 to a round value above the reference's largest tension with head-room for the
  // dynamics (the waves add to the static tension).
  static TensionScale automatic(double referenceMaxTension_N);
};

}  // namespace buoysim
