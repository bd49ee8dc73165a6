// Horizontal directions as bearings: degrees from +X towards +Y (north towards east, MODEL.md
// "Three dimensions"), in [0, 360). Header-only and free of the project's libraries, so
// that the analysis of plain numbers can use it too.
#pragma once

#include <cmath>
#include <numbers>

namespace buoysim {

// The bearing of the horizontal vector (dx, dy); 0 for the zero vector.
inline double bearing_deg(double dx, double dy) {
  double degrees = std::atan2(dy, dx) * (180.0 / std::numbers::pi);
  if (degrees < 0.0) degrees += 360.0;
  // A tiny negative angle plus 360 rounds to 360 itself, which is 0.
  return degrees >= 360.0 ? 0.0 : degrees;
}

// A horizontal displacement as a distance and a bearing (0 for no displacement).
struct HorizontalOffset {
  double distance_m = 0.0;
  double bearing_deg = 0.0;
};
inline HorizontalOffset horizontalOffset(double dx_m, double dy_m) {
  return {std::hypot(dx_m, dy_m), buoysim::bearing_deg(dx_m, dy_m)};
}

}  // namespace buoysim
