#include "analysis/top_motion_period.hpp"

#include <cmath>

namespace buoysim {

std::optional<double> periodicTopMotionPeriod_s(const TopDef& top) {
  if (top.type != TopType::Prescribed || top.motion != TopMotionType::Sinusoid) return std::nullopt;
  std::optional<double> period_s;
  for (const AxisSinusoidDef* axis : {&top.x, &top.y, &top.z}) {
    if (axis->amplitude_m == 0.0) continue;  // a still axis has no period to agree with
    // The same period written twice in a scene is the same double; a relative 1e-12 allows
    // for one computed by a sweep or a --set.
    if (period_s && std::abs(axis->period_s - *period_s) > 1e-12 * *period_s) return std::nullopt;
    if (!period_s) period_s = axis->period_s;
  }
  return period_s;
}

}  // namespace buoysim
