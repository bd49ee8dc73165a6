// A spar's rows of the implicit method's Jacobian (issue 21; MODEL.md "The buoy as a rigid body"):
// the angles' second derivatives (the state's head block, block 0 of the KinematicMatrix) and
// the padeye's acceleration (node 0, block 1) differentiated by the head block, by the padeye's
// position and velocity and by node 1's (block 2, the head reach). The line's rows are the line's
// analytic Jacobian (jacobian.hpp); these rows are
//   d(acc) = (d acc / d body)|F d(body) + G dF,
// with F the line's pull on the padeye and G = d acc / dF exact (the pull enters the equations
// linearly: sparAccelerationByLinePull) times dF from the line's analytic Jacobian (node 0's row
// of ForceJacobian: by node 0 and node 1). What remains by difference quotients is the body's own
// stage at a fixed pull — its pose, loads (spar_loads.hpp) and equations of motion
// (spar_motion.hpp) — by its 6 head and 6 padeye components: 12 forward differences of that
// stage per Jacobian, with the sea at the hull held (SparWater), so none of them sums the sea
// (a storm's right-hand side spends most of its time there). Holding the water leaves out, as
// the line's Jacobian does, how the water's motion and the waterline's elevation change as the
// body moves through the waves: the surface's slope under the waterline (k a, ~0.03 for the
// paper's 1 m waves) and the kinematics' gradients (k a omega). They enter only the Newton
// matrix: they change how fast the Newton iteration converges, not what it converges to.
#pragma once

#include <span>

#include "core/body/spar_loads.hpp"
#include "core/sea/wind.hpp"
#include "core/solver/kinematic_matrix.hpp"

namespace buoysim {

// The line's pull on the padeye (node 0) differentiated by node 0's and node 1's position and
// velocity (N/m, kg/s): ForceJacobian's blocks of node 0.
struct LinePullDerivatives {
  Mat3 byPadeyePosition = Mat3::Zero(), byPadeyeVelocity = Mat3::Zero();
  Mat3 byNextPosition = Mat3::Zero(), byNextVelocity = Mat3::Zero();
};

// The body's state and what its stage reads besides: head (SparStateLayout), the padeye's
// position and velocity, the line's pull F on it and the line node's lumped mass m_0 there.
struct SparStageState {
  std::span<const double> head;
  Vec3 padeye_m = Vec3::Zero(), padeyeVelocity_m_s = Vec3::Zero();
  Vec3 linePull_N = Vec3::Zero();
  double lineNodeMass_kg = 0.0;
};

// Writes the v rows of blocks 0 and 1 (their vq and vv blocks towards blocks 0, 1 and 2) of a
// KinematicMatrix with a head reach; the rest of the matrix is left as it is.
void writeSparJacobianRows(const SparModel& spar, const Ocean& ocean, const Wind& wind, const SparWater& water,
                           const SparStageState& state, const LinePullDerivatives& pull, KinematicMatrix& matrix);

}  // namespace buoysim
