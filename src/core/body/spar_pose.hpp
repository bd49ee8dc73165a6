// Where a spar is and how it moves (MODEL.md "The buoy as a rigid body"): its state is the
// padeye's position and velocity (the line's node 0, so the line sees its top node as before)
// and three Euler angles with their rates, in the state's head block.
//
// Convention: the body frame is the world's (X, Y, Z down) when the spar stands upright, the
// axis e (up the hull) is then -Z. The rotation body -> world is R = Rz(yaw) Ry(pitch) Rx(roll):
// yaw about Z, then pitch about the new Y, then roll about the newest X (intrinsic z-y'-x'', as
// aircraft and OrcaFlex's buoys). The tilt acos(e . up) = acos(cos roll cos pitch) does not
// depend on the yaw, and the angles are singular only at a pitch of 90 degrees, which no
// floating spar reaches (the run stops at a capsize). The angular velocity is
// omega = W(angles) d(angles)/dt with W's columns R_z R_y x, R_z y, z.
#pragma once

#include <Eigen/Geometry>
#include <span>

#include "core/body/spar_model.hpp"
#include "core/vec3.hpp"

namespace buoysim {

// The head block's layout: [roll, pitch, yaw, their three rates].
struct SparStateLayout {
  static constexpr int kSize = 6;
  static constexpr int kRoll = 0, kPitch = 1, kYaw = 2, kRates = 3;
};

struct SparPose {
  Vec3 padeye_m = Vec3::Zero(), padeyeVelocity_m_s = Vec3::Zero();
  Vec3 angles_rad = Vec3::Zero(), angleRates_rad_s = Vec3::Zero();  // roll, pitch, yaw
  Mat3 rotation = Mat3::Identity();  // body -> world
  Vec3 axis = -Vec3::UnitZ();        // e, up the hull
  Vec3 angularVelocity_rad_s = Vec3::Zero();
  Mat3 rateMatrix = Mat3::Identity();  // W
  Vec3 rateBias_rad_s2 = Vec3::Zero(); // dW/dt d(angles)/dt
  double padeyeHeight_m = 0.0;

  // The axis point at height s above the keel, and its velocity v_P + omega x (s - s_P) e.
  Vec3 point_m(double s_m) const { return padeye_m + (s_m - padeyeHeight_m) * axis; }
  Vec3 offset_m(double s_m) const { return (s_m - padeyeHeight_m) * axis; }
  Vec3 pointVelocity_m_s(double s_m) const { return padeyeVelocity_m_s + angularVelocity_rad_s.cross(offset_m(s_m)); }
  Vec3 keel_m() const { return point_m(0.0); }
  double tilt_rad() const;  // of the axis from the vertical
};

// head: the state's head block (SparStateLayout).
SparPose sparPose(const SparModel& spar, std::span<const double> head, const Vec3& padeye_m,
                  const Vec3& padeyeVelocity_m_s);

// R = Rz(yaw) Ry(pitch) Rx(roll).
Mat3 eulerRotation(const Vec3& angles_rad);

}  // namespace buoysim
