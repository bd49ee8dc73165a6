#include "core/solver/kinematic_sunmatrix.hpp"

#include <nvector/nvector_serial.h>

namespace buoysim {

namespace {

SUNMatrix_ID getId(SUNMatrix) { return SUNMATRIX_CUSTOM; }

SUNMatrix clone(SUNMatrix a) {
  const KinematicMatrix& m = kinematicMatrixOf(a);
  return makeKinematicSunMatrix(m.blocks(), m.half(), m.headReach(), a->sunctx);
}

void destroy(SUNMatrix a) {
  if (a == nullptr) return;
  delete static_cast<KinematicMatrix*>(a->content);
  a->content = nullptr;
  SUNMatFreeEmpty(a);
}

int zero(SUNMatrix a) {
  kinematicMatrixOf(a).setZero();
  return SUNMAT_SUCCESS;
}

int copy(SUNMatrix a, SUNMatrix b) {  // B = A
  kinematicMatrixOf(b).copyFrom(kinematicMatrixOf(a));
  return SUNMAT_SUCCESS;
}

int scaleAdd(sunrealtype c, SUNMatrix a, SUNMatrix b) {  // A = c A + B
  kinematicMatrixOf(a).scaleAdd(c, kinematicMatrixOf(b));
  return SUNMAT_SUCCESS;
}

int scaleAddIdentity(sunrealtype c, SUNMatrix a) {  // A = c A + I
  kinematicMatrixOf(a).scaleAddIdentity(c);
  return SUNMAT_SUCCESS;
}

int multiply(SUNMatrix a, N_Vector x, N_Vector y) {
  kinematicMatrixOf(a).multiply(N_VGetArrayPointer(x), N_VGetArrayPointer(y));
  return SUNMAT_SUCCESS;
}

int space(SUNMatrix a, long* realWords, long* integerWords) {
  const KinematicMatrix& m = kinematicMatrixOf(a);
  *realWords = 2 + (KinematicMatrix::kNeighbours * m.blocks() + (m.headReach() ? 1 : 0)) * 2L * m.half() * m.half();
  *integerWords = 2;
  return SUNMAT_SUCCESS;
}

}  // namespace

SUNMatrix makeKinematicSunMatrix(int blocks, int half, bool headReach, SUNContext context) {
  SUNMatrix matrix = SUNMatNewEmpty(context);
  if (matrix == nullptr) return nullptr;
  try {
    matrix->content = new KinematicMatrix(blocks, half, headReach);
  } catch (...) {  // out of memory or an empty shape: no exception may cross into C
    SUNMatFreeEmpty(matrix);
    return nullptr;
  }
  matrix->ops->getid = getId;
  matrix->ops->clone = clone;
  matrix->ops->destroy = destroy;
  matrix->ops->zero = zero;
  matrix->ops->copy = copy;
  matrix->ops->scaleadd = scaleAdd;
  matrix->ops->scaleaddi = scaleAddIdentity;
  matrix->ops->matvec = multiply;
  matrix->ops->space = space;
  return matrix;
}

KinematicMatrix& kinematicMatrixOf(SUNMatrix matrix) { return *static_cast<KinematicMatrix*>(matrix->content); }

}  // namespace buoysim
