// A spar's static attitude for its padeye where it is (MODEL.md "The buoy as a rigid body":
// the quick look): the roll and pitch, yaw 0, at which its own loads (weight, buoyancy, the
// waterplane moment, the current's drag and the wind's) have no moment about the padeye, where
// the line pulls. Newton's method on the two horizontal moments with difference quotients,
// from a given start; the loads at that attitude are what the padeye carries.
#pragma once

#include <Eigen/Core>

#include "core/body/spar_loads.hpp"

namespace buoysim {

struct SparAttitude {
  Eigen::Vector2d angles_rad = Eigen::Vector2d::Zero();  // roll, pitch
  SparLoad load;
  bool balanced = false;  // the moments fell below 1e-12 m g L
};

SparAttitude balanceSparAttitude(const SparModel& spar, const Ocean& calm, const Wind& wind, const Vec3& padeye_m,
                                 const Eigen::Vector2d& start_rad = Eigen::Vector2d::Zero());

}  // namespace buoysim
