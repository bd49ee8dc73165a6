// The analytic Jacobian of the line's right-hand side (eq. 1-2): the net force on every free
// node differentiated by the positions and velocities of the node and its two neighbours,
// stage by stage, each stage's derivative next to the physics it differentiates:
//   tension (eq. 3-14; stiffnessSlope_N), element drag (eq. 15-20; elementDragDerivatives, or
//   morisonDragDerivatives), a Morison segment's directional added mass (node_inertia.hpp),
//   clump drag (clumpDragByNodeVelocity), buoy (eq. 25-28; buoyLoadDerivatives), seabed
//   (eq. 29 and friction; seabedContactDerivatives); weight and buoyancy are constant.
// The water's velocity (waves and current, eq. 21, 31-32) and the free surface are taken as
// independent of the nodes' positions: their gradients (k a omega ~ 0.03 /s and wave slope
// k a ~ 0.04 for the paper's 1 m waves) are small beside the rope's stiffness and the drag's
// own velocity derivative. They enter only the Newton matrix, so they change how fast the
// Newton iteration converges, not what it converges to.
#pragma once

#include <span>
#include <vector>

#include "core/solver/kinematic_matrix.hpp"
#include "core/line/kinematics.hpp"
#include "core/model/model.hpp"
#include "core/sea/ocean.hpp"

namespace buoysim {

// dF_i/dx_j and dF_i/dv_j for the free nodes i = 0..n-1 and j = i - 1 + o, o = 0, 1, 2.
struct ForceJacobian {
  std::vector<Mat3> byPosition, byVelocity;  // index 3 i + o
  int firstFree = 0;  // 1 with a prescribed top: node 0 is not an unknown, its blocks stay 0

  void resize(int freeNodes, int firstFreeNode = 0);
  void setZero();
  // Adds to the blocks of node i by node j (|i - j| <= 1); the fixed anchor is skipped.
  void add(int i, int j, const Mat3& byPosition_N_m, const Mat3& byVelocity_kg_s);
};

// reads: the kinematics and tensions of the same state (computeKinematics, computeTensions)
// and the frozen strain memory; writes every block of `jacobian`.
void computeForceJacobian(const Model& model, const Ocean& ocean, double t_s, const Kinematics& kin,
                          std::span<const double> maxStrain, std::span<const double> tension_N,
                          ForceJacobian& jacobian);

// The accelerations' Jacobian M_i^-1 dF into the v rows of a KinematicMatrix (k = 3); a
// prescribed top's rows stay zero (its equations are d(state)/dt = 0: identity Newton rows). With
// a spar, node i's rows are block i + 1's (after its head block) and node 0's are not written
// (the spar's: spar_jacobian.hpp).
void writeAccelerationJacobian(const Model& model, const Kinematics& kin, const ForceJacobian& forces,
                               KinematicMatrix& matrix);

}  // namespace buoysim
