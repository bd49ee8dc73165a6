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

namespace buoysim {

// Creates the solver for `blocks` blocks of 2 * blockHalf unknowns each. Free with SUNLinSolFree.
SUNLinearSolver makeKinematicBlockSolver(int blocks, int blockHalf, SUNContext context);

}  // namespace buoysim
