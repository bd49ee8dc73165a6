#include "core/body/spar_pose.hpp"

#include <algorithm>
#include <cmath>

namespace buoysim {

Mat3 eulerRotation(const Vec3& angles_rad) {
  const double cr = std::cos(angles_rad.x()), sr = std::sin(angles_rad.x());
  const double cp = std::cos(angles_rad.y()), sp = std::sin(angles_rad.y());
  const double cy = std::cos(angles_rad.z()), sy = std::sin(angles_rad.z());
  Mat3 rx, ry, rz;
  rx << 1, 0, 0, 0, cr, -sr, 0, sr, cr;
  ry << cp, 0, sp, 0, 1, 0, -sp, 0, cp;
  rz << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
  return rz * ry * rx;
}

double SparPose::tilt_rad() const { return std::acos(std::clamp(-axis.z(), -1.0, 1.0)); }

SparPose sparPose(const SparModel& spar, std::span<const double> head, const Vec3& padeye_m,
                  const Vec3& padeyeVelocity_m_s) {
  using L = SparStateLayout;
  SparPose pose;
  pose.padeye_m = padeye_m;
  pose.padeyeVelocity_m_s = padeyeVelocity_m_s;
  pose.padeyeHeight_m = spar.padeye_m;
  pose.angles_rad = {head[L::kRoll], head[L::kPitch], head[L::kYaw]};
  pose.angleRates_rad_s = {head[L::kRates + L::kRoll], head[L::kRates + L::kPitch], head[L::kRates + L::kYaw]};
  pose.rotation = eulerRotation(pose.angles_rad);
  pose.axis = -pose.rotation.col(2);
  // omega = yaw' z + pitch' (Rz y) + roll' (Rz Ry x); d/dt of the last two columns: the yaw
  // turns Rz y, the yaw and the pitch together turn Rz Ry x.
  const double cy = std::cos(pose.angles_rad.z()), sy = std::sin(pose.angles_rad.z());
  const double cp = std::cos(pose.angles_rad.y()), sp = std::sin(pose.angles_rad.y());
  const Vec3 rollAxis(cy * cp, sy * cp, -sp);  // Rz Ry x
  const Vec3 pitchAxis(-sy, cy, 0.0);          // Rz y
  const Vec3 yawAxis = Vec3::UnitZ();
  pose.rateMatrix.col(0) = rollAxis;
  pose.rateMatrix.col(1) = pitchAxis;
  pose.rateMatrix.col(2) = yawAxis;
  const Vec3& rates = pose.angleRates_rad_s;
  pose.angularVelocity_rad_s = pose.rateMatrix * rates;
  const Vec3 yawPitchOmega = rates.z() * yawAxis + rates.y() * pitchAxis;
  pose.rateBias_rad_s2 = rates.x() * yawPitchOmega.cross(rollAxis) + rates.y() * (rates.z() * yawAxis).cross(pitchAxis);
  return pose;
}

}  // namespace buoysim
