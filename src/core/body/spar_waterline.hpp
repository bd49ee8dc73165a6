// Where a spar's axis pierces the sea surface (MODEL.md "The buoy as a rigid body"): the height
// s above the keel at which the axis point keel + s e lies on the surface eta(X, Y), found by
// fixed-point iteration on the surface's elevation where the axis is at the current estimate,
// from the mean surface's crossing. Three steps: the surface's slope under a spar, k a < 0.2,
// contracts the error by that much each. The loads (spar_loads.cpp) cut the hull's strips
// there; the renderer centres its follow camera and draws the foam there, on the sea it draws.
#pragma once

#include <limits>

#include "core/vec3.hpp"

namespace buoysim {

// The height above the keel, unclamped (below 0 when the keel is out of the water, above the
// hull's length when awash; for an axis at or beyond the horizontal, infinity (all under) or 0
// (all out) by the keel's side), and the surface's elevation there (0 in those last cases).
struct AxisWaterline {
  double height_m = 0.0;
  double elevation_m = 0.0;
};

// The height above the keel at which the axis crosses the level Z = -elevation_m, unclamped as
// AxisWaterline's (what axisWaterline iterates on; the loads cut the strips there from the
// elevation it found).
inline double axisHeightAtElevation_m(const Vec3& keel_m, const Vec3& axis, double elevation_m) {
  const double rise = -axis.z();  // > 0 while the spar floats upright-ish
  if (!(rise > 1e-6)) return keel_m.z() > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
  return (keel_m.z() + elevation_m) / rise;
}

// elevation_m(X, Y): the surface's height above the mean level at a horizontal position.
template <class Elevation>
AxisWaterline axisWaterline(const Vec3& keel_m, const Vec3& axis, Elevation&& elevation_m) {
  if (!(-axis.z() > 1e-6)) return {axisHeightAtElevation_m(keel_m, axis, 0.0), 0.0};
  AxisWaterline waterline{keel_m.z() / -axis.z(), 0.0};  // the mean surface's
  for (int iteration = 0; iteration < 3; ++iteration) {
    const Vec3 p = keel_m + waterline.height_m * axis;
    waterline.elevation_m = elevation_m(p.x(), p.y());
    waterline.height_m = axisHeightAtElevation_m(keel_m, axis, waterline.elevation_m);
  }
  return waterline;
}

}  // namespace buoysim
