// The 3-vector of the physics: (X, Y, Z) with X and Y horizontal and Z positive DOWN
// (MODEL.md, "Three dimensions"): seen from above, +Y is 90 degrees clockwise from +X
// (X north, Y east, Z down, as in NED). A 2-D scene is one whose Y stays 0.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "core/bearing.hpp"

namespace buoysim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;  // a derivative of one 3-vector by another (the Jacobian's blocks)

// Length of the horizontal part (X, Y). For Y = 0 this is |X| exactly (sqrt(x^2) = |x| in
// IEEE arithmetic), which keeps a 2-D scene's arithmetic that of the 2-D model.
inline double horizontalLength(const Vec3& v) { return std::sqrt(v.x() * v.x() + v.y() * v.y()); }

// The unit horizontal vector towards direction theta, measured from +X towards +Y.
// theta = 0 gives exactly (1, 0, 0).
inline Vec3 horizontalHeading(double theta_rad) { return {std::cos(theta_rad), std::sin(theta_rad), 0.0}; }

}  // namespace buoysim
