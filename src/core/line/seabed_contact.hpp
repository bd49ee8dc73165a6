// The seabed stage of the right-hand side (eq. 29): a spring under every node below Z = h,
// with optional regularised Coulomb friction, and its derivatives for the Jacobian.
#pragma once

#include "core/line/kinematics.hpp"
#include "core/line/node_forces.hpp"
#include "core/model/model.hpp"
#include "core/vec3.hpp"

namespace buoysim {

// seabed: a node below Z = h is pushed up by N = K_F (Z - h) (eq. 29) and, with friction
// mu > 0, held back by -mu N v_h / max(|v_h|, v_c) (Coulomb, regularised below v_c).
void addSeabedContact(const Model& model, const Kinematics& kin, NodeForces& forces);

// The derivatives of one node's seabed force by its position and velocity (zero off the bed).
struct SeabedContactDerivatives {
  Mat3 byPosition = Mat3::Zero();  // N/m
  Mat3 byVelocity = Mat3::Zero();  // kg/s
};
SeabedContactDerivatives seabedContactDerivatives(const Model& model, const Vec3& position_m, const Vec3& velocity_m_s);

}  // namespace buoysim
