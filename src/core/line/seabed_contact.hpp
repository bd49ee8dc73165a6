// The seabed stage of the right-hand side (eq. 29): a spring under every line node below
// Z = h, with optional damping and regularised Coulomb friction, and its derivatives for the
// Jacobian. The sinker's contact, which holds instead of creeping, is sinker_contact.hpp.
#pragma once

#include "core/line/kinematics.hpp"
#include "core/line/node_forces.hpp"
#include "core/model/model.hpp"
#include "core/vec3.hpp"

namespace buoysim {

// The bed's push on a node penetrating by p = Z - h > 0 with vertical velocity v_Z (Z down):
// N = K p + min(c max(v_Z, 0), K p) (eq. 29 with damping), 0 off the bed. The damping acts only
// against motion into the bed, as MoorDyn's cBot and OrcaFlex's seabed damping do, and never
// beyond the spring's own force: it engages from zero as a node touches down, so the contact
// force has no jump of c v_Z at a landing (a jump at every landing link stalls an adaptive
// integrator at its minimum step), and the bed never pulls.
struct SeabedNormal {
  double force_N = 0.0;             // = byPenetration p + byVelocity v_Z in every case
  double byPenetration_N_m = 0.0;  // dN/dp
  double byVelocity_Ns_m = 0.0;    // dN/dv_Z
};
inline SeabedNormal seabedNormal(double stiffness_N_m, double damping_Ns_m, double penetration_m,
                                 double verticalVelocity_m_s) {
  if (!(penetration_m > 0.0)) return {};
  const double spring_N = stiffness_N_m * penetration_m;
  if (!(verticalVelocity_m_s > 0.0 && damping_Ns_m != 0.0)) return {spring_N, stiffness_N_m, 0.0};
  const double damping_N = damping_Ns_m * verticalVelocity_m_s;
  if (damping_N >= spring_N) return {2.0 * spring_N, 2.0 * stiffness_N_m, 0.0};
  return {spring_N + damping_N, stiffness_N_m, damping_Ns_m};
}
inline double seabedNormalForce_N(double stiffness_N_m, double damping_Ns_m, double penetration_m,
                                  double verticalVelocity_m_s) {
  return seabedNormal(stiffness_N_m, damping_Ns_m, penetration_m, verticalVelocity_m_s).force_N;
}

// seabed: a node below Z = h is pushed up by N (seabedNormalForce_N) and, with friction
// mu > 0, held back by -mu N v_h / max(|v_h|, v_c) (Coulomb, regularised below v_c).
void addSeabedContact(const Model& model, const Kinematics& kin, NodeForces& forces);

// The derivatives of one node's seabed force by its position and velocity (zero off the bed).
struct SeabedContactDerivatives {
  Mat3 byPosition = Mat3::Zero();  // N/m
  Mat3 byVelocity = Mat3::Zero();  // kg/s
};
SeabedContactDerivatives seabedContactDerivatives(const Model& model, int node, const Vec3& position_m,
                                                  const Vec3& velocity_m_s);

}  // namespace buoysim
