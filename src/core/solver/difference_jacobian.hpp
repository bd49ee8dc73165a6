// The Jacobian of a second-order block chain (OdeProblem::kinematicBlockSize) by forward
// differences of the right-hand side: dq/dt = v gives the q rows exactly (qq = 0, qv = 1);
// the v rows come from perturbing one component of every third block at once (a block
// couples only to its neighbours, and block 0 of a head reach to block 2, whose colours differ),
// 3 * 2k RHS calls for the whole matrix. What the implicit
// method uses without an analytic Jacobian, and the reference analytic ones are tested against.
#pragma once

#include <span>

#include "core/solver/kinematic_matrix.hpp"
#include "core/solver/ode.hpp"

namespace buoysim {

// Fills `jacobian` at (t, y), f0 = f(t, y). perturbed and f1 are scratch of y's size. Returns
// false (jacobian incomplete) when a perturbed RHS is not finite; exceptions from the RHS
// propagate. rhsCalls, if given, is increased by the RHS calls made.
bool differenceKinematicJacobian(const RhsFunction& rhs, double t_s, std::span<const double> y,
                                 std::span<const double> f0, KinematicMatrix& jacobian, std::span<double> perturbed,
                                 std::span<double> f1, long* rhsCalls = nullptr);

}  // namespace buoysim
