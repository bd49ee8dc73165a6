// The water: regular Airy waves in finite depth travelling towards theta_w (eq. 31-32,
// MODEL.md "Three dimensions") or an irregular sea of many such components (MODEL.md
// "Irregular seas", IrregularSea), plus a current that may vary with depth. Frame: X, Y
// horizontal, Z positive DOWN from the mean free surface. The renderer draws the same field,
// so the picture matches the physics.
#pragma once

#include <memory>
#include <span>

#include "core/sea/current_profile.hpp"
#include "core/sea/irregular_sea.hpp"
#include "core/model/model_def.hpp"
#include "core/vec3.hpp"

namespace buoysim {

// Wave number k of a wave of angular frequency omega in depth h: the root of
// omega^2 = g k tanh(k h), by Newton's method from a deep/shallow blend.
double solveDispersion(double omega_rad_s, double depth_m, double gravity_m_s2);

class Ocean {
 public:
  Ocean() = default;
  Ocean(const WaterDef& water, const WaveDef& waves, const CurrentDef& current);

  double depth_m() const { return depth_m_; }
  double density_kg_m3() const { return density_kg_m3_; }
  double gravity_m_s2() const { return gravity_m_s2_; }
  const CurrentProfile& current() const { return current_; }
  // Regular: H, T_w, k, omega. Irregular: H_s = 4 sqrt(m0), and the period, wave number and
  // frequency of the largest component.
  double waveHeight_m() const { return sea_ ? sea_->significantHeight_m() : 2.0 * amplitude_m_; }
  double wavePeriod_s() const { return sea_ ? sea_->peakPeriod_s() : period_s_; }
  double waveNumber_rad_m() const { return sea_ ? sea_->peakWavenumber_rad_m() : k_rad_m_; }
  double angularFrequency_rad_s() const;
  double wavelength_m() const;
  bool hasWaves() const { return amplitude_m_ > 0.0 || sea_ != nullptr; }
  // The irregular sea's components and kinematics; null for a regular wave or still water.
  const IrregularSea* irregularSea() const { return sea_.get(); }
  // theta_w, where the waves travel TO (rad, from +X towards +Y), and its unit vector.
  double waveDirection_rad() const { return direction_rad_; }
  const Vec3& waveHeading() const { return heading_; }

  // t_r of the start-up ramp 1/2 (1 - cos(pi t / t_r)); 0 = none.
  double rampDuration_s() const { return ramp_s_; }
  // Amplitude a(t) including the start-up ramp; H/2 after the ramp.
  double amplitude_m(double t_s) const;

  // Surface elevation eta (positive UP, metres above the mean level) at (X, Y), t.
  double elevation_m(double x_m, double y_m, double t_s) const;
  // Z of the free surface (positive down) = -elevation.
  double surfaceZ_m(double x_m, double y_m, double t_s) const { return -elevation_m(x_m, y_m, t_s); }

  // Water velocity (waves + current) at a point; kinematics evaluated at max(Z, 0).
  Vec3 velocity_m_s(const Vec3& position_m, double t_s) const;

  // The water's velocity (waves + current), acceleration and the waves' dynamic pressure at a
  // point, kinematics at max(Z, 0) (a regular wave) or stretched (irregular): what a rigid
  // body's strips (Froude-Krylov) and faces feel. The current is steady.
  struct WaterMotion {
    Vec3 velocity_m_s = Vec3::Zero();
    Vec3 acceleration_m_s2 = Vec3::Zero();
    double dynamicPressure_Pa = 0.0;
  };
  WaterMotion waterMotion(const Vec3& position_m, double t_s) const;
  // waterMotion at the axis points origin + s_i axis for the heights s_i (out[i]): an irregular
  // sea's through IrregularSea::axisMotions (stretched with eta_ref, the surface where the axis
  // pierces it; `scratch` its), a regular wave's point by point.
  void waterMotionsAlongAxis(const Vec3& origin_m, const Vec3& axis, std::span<const double> heights_m, double t_s,
                             double etaRef_m, std::span<WaterMotion> out, SeaAxisScratch& scratch) const;

  // Water particle displacement about its mean position, Z down.
  Vec3 displacement_m(const Vec3& position_m, double t_s) const;
  // A regular wave's particle orbit at depth Z after the ramp (eq. 32): its semi-axes
  // a cosh(k(h - Z)) / sinh(kh) along the heading and a sinh(k(h - Z)) / sinh(kh) vertically,
  // in the overflow-free form velocity_m_s uses; 0 without a regular wave.
  struct Orbit {
    double horizontal_m = 0.0, vertical_m = 0.0;
  };
  Orbit orbit_m(double z_m) const;

  // velocity_m_s at many points at one time (the dynamics' nodes); an irregular sea shares
  // its per-component work between the points (IrregularSea::waterVelocities_m_s).
  void waterVelocities_m_s(std::span<const Vec3> positions_m, double t_s, std::span<Vec3> velocity_m_s,
                           SeaCache& cache) const;
  // elevation_m on the grid x_i = x0 + i dx (i < nx), y_j = y0 + j dy (j < ny), into
  // out[j nx + i] (size nx ny): what a renderer's water mesh needs, cheaply.
  void elevationGrid_m(double x0_m, double dx_m, int nx, double y0_m, double dy_m, int ny, double t_s,
                       std::span<double> out_m) const;

  // The same field without waves: what statics uses.
  Ocean withoutWaves() const;

 private:
  double phase_rad(double x_m, double y_m, double t_s) const;

  double depth_m_ = 60.0;
  double density_kg_m3_ = 1025.0;
  double gravity_m_s2_ = 9.81;
  CurrentProfile current_;
  double direction_rad_ = 0.0;
  Vec3 heading_ = Vec3::UnitX();
  double amplitude_m_ = 0.0;  // H/2
  double period_s_ = 10.0;
  double ramp_s_ = 0.0;
  double omega_rad_s_ = 0.0;
  double k_rad_m_ = 0.0;
  double bottomReflection_ = 0.0;  // e^{-2 k h}
  std::shared_ptr<const IrregularSea> sea_;  // immutable, shared by copies
};

}  // namespace buoysim
