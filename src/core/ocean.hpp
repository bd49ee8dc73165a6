// The water: regular Airy waves in finite depth plus a uniform current (eq. 31-32).
// Frame: X horizontal (+ in the direction of wave travel), Z positive DOWN from the mean
// free surface. The renderer draws the same field, so the picture matches the physics.
#pragma once

#include "model_def.hpp"

namespace buoysim {

struct Vec2 {
  double x = 0.0;
  double z = 0.0;  // positive down
};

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
  double currentSpeed_m_s() const { return current_m_s_; }
  double waveHeight_m() const { return 2.0 * amplitude_m_; }
  double wavePeriod_s() const { return period_s_; }
  double waveNumber_rad_m() const { return k_rad_m_; }
  double angularFrequency_rad_s() const { return omega_rad_s_; }
  double wavelength_m() const;
  bool hasWaves() const { return amplitude_m_ > 0.0; }

  // Amplitude a(t) including the start-up ramp; H/2 after the ramp.
  double amplitude_m(double t_s) const;

  // Surface elevation eta (positive UP, metres above the mean level) at X, t.
  double elevation_m(double x_m, double t_s) const;
  // Z of the free surface (positive down) = -elevation.
  double surfaceZ_m(double x_m, double t_s) const { return -elevation_m(x_m, t_s); }

  // Water velocity (waves + current) at (X, Z); kinematics evaluated at max(Z, 0).
  Vec2 velocity_m_s(double x_m, double z_m, double t_s) const;

  // Water particle displacement (xi, zeta) about its mean position (X, Z), Z down.
  Vec2 displacement_m(double x_m, double z_m, double t_s) const;

  // The same field without waves: what statics uses.
  Ocean withoutWaves() const;

 private:
  double depth_m_ = 60.0;
  double density_kg_m3_ = 1025.0;
  double gravity_m_s2_ = 9.81;
  double current_m_s_ = 0.0;
  double amplitude_m_ = 0.0;  // H/2
  double period_s_ = 10.0;
  double ramp_s_ = 0.0;
  double omega_rad_s_ = 0.0;
  double k_rad_m_ = 0.0;
  double bottomReflection_ = 0.0;  // e^{-2 k h}
};

}  // namespace buoysim
