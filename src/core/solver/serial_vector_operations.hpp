// Compiled replacements for the arithmetic of SUNDIALS's serial N_Vector. The distribution's
// SUNDIALS libraries are built without optimisation, so that each element of a linear sum
// costs about 20 instructions there: CVODE's vector arithmetic then took ~40% of a BDF2 run.
// The same operations compiled with the project's flags give the same results to the bit:
// each one keeps the serial vector's formula for every special case (e.g. a (x + y) for
// a x + a y), and the fused and vector-array operations are installed with the formulas of
// the loops over single operations that CVODE otherwise calls.
#pragma once

#include <sundials/sundials_nvector.h>

namespace buoysim {

// Replaces the operations of a serial vector (before it is cloned: clones inherit them).
void installSerialVectorOperations(N_Vector vector);

}  // namespace buoysim
