// A prescribed top end (issue 13; MoorDyn's coupled point, OrcaFlex's prescribed vessel
// motion): the line's top node follows a given track instead of the free buoy of eq. 25-30.
// Every motion is written p(t) = p0 + r(t) u(t): p0 the position the statics hold the top at,
// u(t) the excursion, r(t) = 1/2 (1 - cos(pi t / t_r)) for t < t_r (1 after) the start-up ramp
// of the waves (MODEL.md "Ocean"). Velocity and acceleration are the exact time derivatives
// of p, ramp included, so the track and its velocity never disagree.
//   sinusoid:      u_c(t) = A_c sin(2 pi t / T_c + phi_c) per axis c
//   airy_particle: u(t) = the displacement (eq. 32) of the water particle whose mean position
//                  is p0 in the scene's regular wave: a small buoy riding the water
//   table:         u(t) = q(t) - q(t_0), q the rows interpolated with a continuous velocity
//                  (cubic Hermite on the given velocities, else modified Akima), held at the
//                  first / last row outside the table (at rest there)
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "core/model/model_def.hpp"
#include "core/sea/ocean.hpp"
#include "core/vec3.hpp"

namespace buoysim {

struct TopKinematics {
  Vec3 position_m = Vec3::Zero();
  Vec3 velocity_m_s = Vec3::Zero();
  Vec3 acceleration_m_s2 = Vec3::Zero();
};

class TopMotion {
 public:
  TopMotion() = default;  // a free buoy: no prescribed motion
  // def: a validated TopDef (validateModelDef); ocean: the scene's, for airy_particle.
  TopMotion(const TopDef& def, const Ocean& ocean);

  bool prescribed() const { return prescribed_; }
  TopKinematics at(double t_s) const;
  // Position and velocity only (acceleration left 0): what every right-hand side needs; the
  // acceleration (a table's costs four more spline slopes) only the fairlead force's inertia.
  TopKinematics path(double t_s) const;

 private:
  // One axis of the excursion u and its first two time derivatives, unramped.
  struct Excursion {
    Vec3 value = Vec3::Zero(), rate = Vec3::Zero(), acceleration = Vec3::Zero();
  };
  Excursion excursion(double t_s, bool withAcceleration) const;
  TopKinematics kinematics(double t_s, bool withAcceleration) const;

  bool prescribed_ = false;
  TopMotionType type_ = TopMotionType::Sinusoid;
  Vec3 meanPosition_m_ = Vec3::Zero();  // p0 (a table's first row); the top is at p0 + r u
  double ramp_s_ = 0.0;
  // sinusoid
  Vec3 amplitude_m_ = Vec3::Zero(), angularFrequency_rad_s_ = Vec3::Zero(), phase_rad_ = Vec3::Zero();
  // airy_particle: a_h = a cosh(k(h - Z)) / sinh(kh), a_v = a sinh(k(h - Z)) / sinh(kh) at p0
  double horizontalAmplitude_m_ = 0.0, verticalAmplitude_m_ = 0.0, waveNumber_rad_m_ = 0.0, omega_rad_s_ = 0.0;
  Vec3 waveHeading_ = Vec3::UnitX();
  // table: per axis, the interpolant and its slope (boost.math)
  std::array<std::function<double(double)>, 3> tableValue_, tableSlope_;
  double tableStart_s_ = 0.0, tableEnd_s_ = 0.0;
};

// The fewest rows of a motion table: boost's makima needs four points, the Hermite two.
inline constexpr std::size_t kMinAkimaRows = 4;
inline constexpr std::size_t kMinHermiteRows = 2;

}  // namespace buoysim
