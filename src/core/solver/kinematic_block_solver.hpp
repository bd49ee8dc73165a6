// A SUNDIALS linear solver for the Newton systems (I - gamma J) x = b of a second-order
// system whose state is a chain of blocks [q (k), v (k)] with dq/dt = v (OdeProblem::
// kinematicBlockSize). Then M = I - gamma J has q-rows [I, -gamma I], and eliminating x_q =
// b_q + gamma x_v leaves the k-by-k block-tridiagonal system
//   (M_vv + gamma M_vq) x_v = b_v - M_vq b_q,
// factored by block Thomas elimination without pivoting (for the small gamma of accurate
// steps the matrix is near I; for large gamma it approaches gamma^2 K / m, a stiffness
// matrix: both are safely factorisable). A quarter of the unknowns and no pivoting make it
// several times cheaper than the band LU on the full matrix. Reads the KinematicMatrix that
// CVODE assembles (kinematic_sunmatrix.hpp); gamma = -qv / qq from its q rows.
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

#include <memory>

#include "core/solver/kinematic_matrix.hpp"

namespace buoysim {

// The same factorisation for a caller that is not CVODE (the generalised-alpha integrator):
// factor a Newton matrix M held in a KinematicMatrix (q rows qq I, qv I), then solve M x = b
// for full 2kN vectors, as often as needed.
class KinematicBlockFactorisation {
 public:
  // half = k, 1 to 3; headReach as the matrices it will factor (KinematicMatrix).
  KinematicBlockFactorisation(int blocks, int half, bool headReach = false);
  ~KinematicBlockFactorisation();
  KinematicBlockFactorisation(const KinematicBlockFactorisation&) = delete;
  KinematicBlockFactorisation& operator=(const KinematicBlockFactorisation&) = delete;

  bool factor(const KinematicMatrix& matrix);  // false: a singular or non-finite pivot
  void solve(const double* b, double* x);      // x = M^-1 b; x and b must not alias

 private:
  struct Factors;
  std::unique_ptr<Factors> factors_;
};

// Creates the solver for `blocks` blocks of 2 * blockHalf unknowns each, with or without a head
// reach (KinematicMatrix). Free with SUNLinSolFree.
SUNLinearSolver makeKinematicBlockSolver(int blocks, int blockHalf, bool headReach, SUNContext context);

}  // namespace buoysim
