// The start-up ramp of the waves and of a prescribed top's motion (MODEL.md "Ocean"):
// r(t) = 1/2 (1 - cos(pi t / t_r)) for 0 < t < t_r, 0 before, 1 from t_r on (and for t_r = 0).
#pragma once

#include <cmath>
#include <numbers>

namespace buoysim {

inline double startupRamp(double t_s, double ramp_s) {
  if (t_s >= ramp_s) return 1.0;
  if (t_s <= 0.0) return 0.0;
  return 0.5 * (1.0 - std::cos(std::numbers::pi * t_s / ramp_s));
}

// r and its first two time derivatives.
struct StartupRamp {
  double value = 1.0, rate_1_s = 0.0, acceleration_1_s2 = 0.0;
};
inline StartupRamp startupRampWithRates(double t_s, double ramp_s) {
  if (t_s >= ramp_s) return {};
  if (t_s <= 0.0) return {0.0, 0.0, 0.0};
  const double w = std::numbers::pi / ramp_s, phase = std::numbers::pi * t_s / ramp_s;
  return {0.5 * (1.0 - std::cos(phase)), 0.5 * w * std::sin(phase), 0.5 * w * w * std::cos(phase)};
}

}  // namespace buoysim
