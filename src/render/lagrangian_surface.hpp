// The sea surface as its water particles see it: the Lagrangian reading of the field's linear
// waves (Gerstner, 1802; in pictures since Fournier & Reeves, 1986, and Tessendorf, 2001).
// The particle of the surface whose mean place (its label) is X0 sits, at time t, at
//   X = X0 + xi(X0, t),  height eta(X0, t),
// with xi = -sum a_j coth(k_j h) (k_j / |k_j|) sin psi_j and eta = sum a_j cos psi_j (eq. 32 at
// Z = 0, summed as the Ocean sums its components): the same linear waves, read at the
// particles instead of at fixed points. The particles crowd together under the crests and
// spread apart in the troughs, so crests sharpen and troughs widen, as in a real sea; the
// surface's area shrinks by the Jacobian J = det(I + d xi / d X0), which is < 1 under the
// crests (whitecap_foam.hpp breaks the sea where it falls low enough; here from central
// differences of the sampled displacement, the displacement the picture draws).
//
// Drawn as a height field, the surface's elevation above a fixed point X is eta at the
// label X0 whose particle is there: X0 + xi(X0) = X, solved by fixed-point iteration
// (|d xi / d X0| stays well below 1 until the sea breaks). That elevation differs from the
// linear eta(X) by second-order terms: on average by -sum k_j a_j^2 coth(k_j h) / 2 (the
// particles' crowding under the crests; meanLevelOffset_m), which the picture adds back so
// that the drawn sea's mean level is the simulation's, and otherwise by a Stokes-like
// second harmonic (SurfacePatch keeps the buoy's own waterline on the simulated eta).
//
// Sampled on a square grid of labels (the surface patch's texels), by separable sums:
// psi_j = kx_j X0_i + (ky_j Y0_r + phase_j - omega_j t), so that per wave the cosines and
// sines along X are made once per renderer, along Y once per renderer and turned by the
// time phase once per frame, and each grid point costs a few multiplications per wave.
// Only the waves the grid resolves take part (at least kSamplesPerWavelength texels a
// wavelength): shorter ones would alias into false patterns; their slopes are handed to
// the shading as roughness (unresolvedSlopeVariance).
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "render/surface_field.hpp"

namespace buoysim {

// Per label (row-major, j n + i for label (i along X, j along Y)): the particle's height
// and horizontal displacement.
struct LagrangianSamples {
  std::vector<float> eta_m, xiX_m, xiY_m;
};

class LagrangianSurface {
 public:
  // Labels X0 = origin + spacing (i, j), 0 <= i, j < size.
  LagrangianSurface(std::span<const SurfaceWave> waves, const Eigen::Vector2d& origin_m, double spacing_m, int size);

  // The samples at time t, the waves scaled by `ramp` (the start-up ramp).
  void sample(double t_s, double ramp, LagrangianSamples& out) const;

  // det(I + d xi / d X0) per label, the surface's local area over its mean area, by central
  // differences of the samples (one-sided at the grid's edges).
  void jacobians(const LagrangianSamples& samples, std::vector<float>& out) const;

  // Each point of the same grid taken as a fixed point X: the label whose particle is at X
  // (the inverse of X0 -> X0 + xi(X0), with xi interpolated bilinearly between the labels),
  // and there the particle's height and a field `carried` by the labels (the foam),
  // bilinearly, into eta_m and carriedOut (point k = j size + i).
  void atFixedPoints(const LagrangianSamples& samples, const std::vector<float>& carried, std::vector<float>& eta_m,
                     std::vector<float>& carriedOut) const;

  // sum k_j a_j^2 coth(k_j h) / 2 over the sampled waves at full amplitude (times ramp^2 at a
  // ramp): the Eulerian mean of the Lagrangian surface lies this far below the mean level.
  double meanLevelOffset_m() const { return meanLevelOffset_m_; }
  // sum a_j^2 k_j^2 / 2 of the waves too short for the grid: their slopes' variance.
  double unresolvedSlopeVariance() const { return unresolvedSlopeVariance_; }
  int sampledWaves() const { return static_cast<int>(amplitude_m_.size()); }
  int size() const { return size_; }
  double spacing_m() const { return spacing_m_; }

  static constexpr double kSamplesPerWavelength = 4.0;
  // Fixed-point steps of atFixedPoints: the error shrinks by |d xi / d X0| <= ~0.3 each step, from
  // ~0.3 |xi| after the first (on the storm scene, to some 4 cm, a few millimetres of height).
  static constexpr int kInversionSteps = 3;

 private:
  int size_;
  double spacing_m_;
  Eigen::Vector2d origin_m_;
  // Per sampled wave: amplitude, omega, phase and the weights of the sums: xi = xiWeight *
  // a sin(psi).
  std::vector<double> amplitude_m_, omega_rad_s_, phase_rad_;
  std::vector<float> xiXWeight_, xiYWeight_;
  // cos and sin of kx X0_i (wave-major: [w size + i]) and of ky Y0_j (the same).
  std::vector<float> columnCos_, columnSin_, rowCos_, rowSin_;
  double meanLevelOffset_m_ = 0.0;
  double unresolvedSlopeVariance_ = 0.0;
  mutable std::vector<float> rowA_, rowB_;  // per frame: a cos, a sin of each wave's row phase
};

}  // namespace buoysim
