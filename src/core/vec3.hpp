// The 3-vector of the physics: (X, Y, Z) with X and Y horizontal and Z positive DOWN
// (MODEL.md, "Three dimensions"): seen from above, +Y is 90 degrees clockwise from +X
// (X north, Y east, Z down, as in NED). A 2-D scene is one whose Y stays 0.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace buoysim {

using Vec3 = Eigen::Vector3d;

// Length of the horizontal part (X, Y). For Y = 0 this is |X| exactly (sqrt(x^2) = |x| in
// IEEE arithmetic), which keeps a 2-D scene's arithmetic that of the 2-D model.
inline double horizontalLength(const Vec3& v) { return std::sqrt(v.x() * v.x() + v.y() * v.y()); }

// The unit horizontal vector towards direction theta, measured from +X towards +Y.
// theta = 0 gives exactly (1, 0, 0).
inline Vec3 horizontalHeading(double theta_rad) { return {std::cos(theta_rad), std::sin(theta_rad), 0.0}; }

// A horizontal displacement as a distance and a bearing, the bearing in degrees from +X
// towards +Y in [0, 360) (0 for no displacement).
struct HorizontalOffset {
  double distance_m = 0.0;
  double bearing_deg = 0.0;
};
inline HorizontalOffset horizontalOffset(double dx_m, double dy_m) {
  const double distance_m = std::hypot(dx_m, dy_m);
  if (distance_m == 0.0) return {};
  double bearing_deg = std::atan2(dy_m, dx_m) * (180.0 / 3.14159265358979323846);
  if (bearing_deg < 0.0) bearing_deg += 360.0;
  if (bearing_deg >= 360.0) bearing_deg -= 360.0;
  return {distance_m, bearing_deg};
}

}  // namespace buoysim
