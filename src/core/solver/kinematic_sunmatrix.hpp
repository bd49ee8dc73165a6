// A SUNMatrix (SUNMATRIX_CUSTOM) holding a KinematicMatrix: what CVODE's direct linear solver
// interface assembles the Newton matrix in for the kinematic block solver, in place of a band
// matrix. Implements clone, destroy, zero, copy, scaleadd, scaleaddi, matvec and space.
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_matrix.h>

#include "core/solver/kinematic_matrix.hpp"

namespace buoysim {

// nullptr if out of memory. Free with SUNMatDestroy.
SUNMatrix makeKinematicSunMatrix(int blocks, int half, bool headReach, SUNContext context);

// The matrix inside a SUNMatrix made by makeKinematicSunMatrix (or cloned from one).
KinematicMatrix& kinematicMatrixOf(SUNMatrix matrix);

}  // namespace buoysim
