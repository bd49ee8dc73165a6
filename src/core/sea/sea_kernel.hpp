// The arithmetic of an irregular sea's batched kinematics (IrregularSea::waterVelocities_m_s):
// for one node, the sums over the components of eta and of the wave velocity, from the
// node's anchor factors and the time phases (MODEL.md "Irregular seas").
//
// Speed and reproducibility: each sum is kept in kSeaLanes partial sums, component j in
// lane j mod kSeaLanes, added in one fixed order at the end. The order is the source's, not
// the vector unit's, so every instruction set gives the same bits; and the independent
// lanes let the loops run at the vector unit's width (the functions are compiled for AVX-512,
// AVX2 and baseline x86-64 and picked at load time, without fused multiply-adds, whose
// rounding would differ). Component arrays are padded to a multiple of kSeaLanes with
// components of zero amplitude and zero wave number, which add exactly nothing.
#pragma once

#include <cstddef>

#include "core/vec3.hpp"

namespace buoysim {

inline constexpr std::size_t kSeaLanes = 8;

// Round up to the padded component count.
inline constexpr std::size_t seaLanesPadded(std::size_t count) {
  return (count + kSeaLanes - 1) / kSeaLanes * kSeaLanes;
}

// Per component (structure of arrays, padded): what the node loops read.
struct SeaComponentArrays {
  const double* kx = nullptr;             // k_j cos theta_j
  const double* ky = nullptr;             // k_j sin theta_j
  const double* k = nullptr;              // k_j
  const double* amplitude_m = nullptr;    // a_j
  const double* velocityScale = nullptr;  // a_j omega_j / (1 - e^{-2 k_j h})
  const double* cosDirection = nullptr;   // cos theta_j
  const double* sinDirection = nullptr;   // sin theta_j
  std::size_t count = 0;                  // a multiple of kSeaLanes
};

// Phases: cos, sin of psi_j = k_j . X - omega_j t + phi_j into cosPsi, sinPsi, from the
// anchor's cos0, sin0 (of k_j . X0), the horizontal offset (dx, dy) = X - X0 (|k_j . offset|
// <= 0.0708, angle-addition series) and the time phases timeCos, timeSin (of phi_j - omega_j t).
// Returns sum_j a_j cos psi_j: eta before the ramp.
double seaPhasesAndElevation_m(const SeaComponentArrays& sea, double dx_m, double dy_m, const double* cos0,
                               const double* sin0, const double* timeCos, const double* timeSin, double* cosPsi,
                               double* sinPsi);

// Velocity: sum_j of the component's velocity at the kinematic depth Z0 + dz from the
// anchor's e^{-k_j Z0}, e^{-2 k_j (h - Z0)} (|k_j dz| <= 0.05, exponential series) and the
// phases. Before the ramp.
Vec3 seaVelocitySum_m_s(const SeaComponentArrays& sea, double dz_m, const double* decay0, const double* reflect0,
                        const double* cosPsi, const double* sinPsi);

}  // namespace buoysim
