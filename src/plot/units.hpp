// Unit conversions used by the figures. SI inside; the paper reports tensions in lbf.
#pragma once

namespace buoysim {

inline constexpr double kNewtonsPerLbf = 4.44822;  // the paper's conversion (MODEL.md)
inline constexpr double kNewtonsPerKilonewton = 1000.0;

constexpr double lbfFromNewtons(double force_N) { return force_N / kNewtonsPerLbf; }
constexpr double newtonsFromLbf(double force_lbf) { return force_lbf * kNewtonsPerLbf; }
constexpr double kilonewtonsFromNewtons(double force_N) { return force_N / kNewtonsPerKilonewton; }

}  // namespace buoysim
