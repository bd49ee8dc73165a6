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

// Per component (padded) for an axis point's motion (IrregularSea::axisMotions): the velocity's,
// acceleration's and dynamic pressure's amplitudes with cosh(k(h - Z')) / sinh(kh) =
// e^{-kZ'} (1 + e^{-2k(h - Z')}) / (1 - e^{-2kh}) and sinh likewise: the divisions' 1 / (1 - e^{-2kh})
// folded in; and the directions.
struct SeaMotionArrays {
  const double* velocityScale = nullptr;      // a_j omega_j / (1 - e^{-2 k_j h})
  const double* accelerationScale = nullptr;  // a_j omega_j^2 / (1 - e^{-2 k_j h})
  const double* pressureScale = nullptr;      // a_j omega_j^2 / (k_j (1 - e^{-2 k_j h})) (p_d / rho, m^2/s^2)
  const double* cosDirection = nullptr;
  const double* sinDirection = nullptr;
  std::size_t count = 0;                      // a multiple of kSeaLanes
};

// The sums over the components of an axis point's velocity, acceleration and dynamic pressure
// over the density (IrregularSea::Motion before the ramp), from cos, sin psi_j and the depth
// factors e^{-k_j Z'}, e^{-2 k_j (h - Z')} at its kinematic depth Z'.
struct SeaMotionSums {
  Vec3 velocity_m_s = Vec3::Zero();
  Vec3 acceleration_m_s2 = Vec3::Zero();
  double pressure_m2_s2 = 0.0;
};
SeaMotionSums seaMotionSums(const SeaMotionArrays& sea, const double* cosPsi, const double* sinPsi, const double* decay,
                            const double* reflect);

// From one axis point to the next: psi_j += the step's angle (its cos, sin), by angle addition.
void seaRotatePhases(std::size_t count, const double* cosStep, const double* sinStep, double* cosPsi, double* sinPsi);
// values_j *= factor_j (the depth factors' steps).
void seaScale(std::size_t count, const double* factor, double* values);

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
