// The nodes' inertia (eq. 1-2: M_i). With the paper's isotropic added mass a node's mass is a
// number; a Morison segment's added mass differs along (C_at) and across (C_an) the element
// (MoorDyn, OrcaFlex), so a node beside one has a mass matrix
//   M_i = nodeMass_i I + sum over its elements e of 1/2 axialAddedMassExcess_e t_e t_e^T,
// which turns with the line. The accelerations solve M_i a_i = F_i.
#pragma once

#include <span>

#include "core/line/jacobian.hpp"
#include "core/line/kinematics.hpp"
#include "core/model/model.hpp"

namespace buoysim {

Mat3 nodeMassMatrix_kg(const Model& model, const Kinematics& kin, int node);

// a = M^-1 F; for a node of scalar mass exactly F (1 / M), the paper model's arithmetic.
Vec3 nodeAcceleration_m_s2(const Model& model, const Kinematics& kin, int node, const Vec3& force_N);

// M^-1 as a matrix (for the Jacobian's rows).
Mat3 inverseNodeMass_1_kg(const Model& model, const Kinematics& kin, int node);

// M a = F differentiated at fixed F: d a = M^-1 (dF - dM a). Adds -d(M_i a_i)/dx_j (a_i frozen,
// the accelerations of the same state) to the force blocks, so that M^-1 times them is da/dx.
// With M = m I + c t t^T for an element's share c: d(t t^T a)/dx_{e+1} = (t a^T + (t.a) I) P / L.
void addDirectionalInertiaDerivatives(const Model& model, const Kinematics& kin,
                                      std::span<const Vec3> acceleration_m_s2, ForceJacobian& jacobian);

}  // namespace buoysim
