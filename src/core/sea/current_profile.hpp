// The current: a horizontal water velocity that depends on depth only (MODEL.md, "Three
// dimensions"). Uniform (the paper's, eq. 21), a power law U_s ((h - Z)/h)^(1/p), or a table
// of (depth, speed, direction) interpolated linearly in depth and held constant beyond its
// ends. Directions say where the water goes TO, measured from +X towards +Y.
#pragma once

#include <vector>

#include "core/model/model_def.hpp"
#include "core/vec3.hpp"

namespace buoysim {

class CurrentProfile {
 public:
  CurrentProfile() = default;
  CurrentProfile(const CurrentDef& def, double depth_m);

  // Horizontal velocity (X, Y, 0) at depth z_m (Z down); evaluated at Z clamped to [0, h].
  Vec3 velocity_m_s(double z_m) const;
  double speed_m_s(double z_m) const;

  // True when the water is still at every depth.
  bool isCalm() const { return calm_; }
  // True when the velocity points one way (or its opposite) at every depth, so that a
  // static line lies in the vertical plane along direction_rad().
  bool hasOneDirection() const { return oneDirection_; }
  // The single direction of such a profile (rad, from +X towards +Y); the surface
  // direction otherwise.
  double direction_rad() const { return direction_rad_; }
  // At the mean surface, for reports and the picture's annotations.
  double surfaceSpeed_m_s() const { return speed_m_s(0.0); }
  double surfaceDirection_deg() const;
  CurrentProfileType type() const { return type_; }

 private:
  struct Row {
    double depth_m;
    double speed_m_s;
    double direction_rad;  // unwrapped against the row above: |step| <= pi
  };

  CurrentProfileType type_ = CurrentProfileType::Uniform;
  double depth_m_ = 60.0;
  double speed_m_s_ = 0.0;       // Uniform and Power
  double direction_rad_ = 0.0;
  Vec3 heading_ = Vec3::UnitX();  // Uniform and Power
  Vec3 uniform_m_s_ = Vec3::Zero();
  double inverseExponent_ = 1.0 / 7.0;
  std::vector<Row> rows_;
  bool calm_ = true;
  bool oneDirection_ = true;
};

}  // namespace buoysim
