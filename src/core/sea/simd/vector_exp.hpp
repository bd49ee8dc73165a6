// Exponentials of many arguments at once, for an irregular sea's depth factors e^{-k_j Z0}
// and e^{-2 k_j (h - Z0)} when a node's depth anchor moves (IrregularSea). Like
// vector_trig.hpp: within 2 ulp of the C library's, the same bits on every machine and
// instruction set, in a loop that vectorises.
//
// Method: n = the nearest integer to x / ln 2; r = x - n ln 2 in two parts (Cody and Waite);
// the Taylor series of e^r to r^13 on |r| <= ln 2 / 2 (remainder below 5e-18); times 2^n
// by adding n to the exponent bits.
#pragma once

#include <cstddef>

namespace buoysim {

// The arguments the scaling is exact for (normal results); beyond, the C library.
inline constexpr double kVectorExpLimit = 700.0;

// out[i] = exp(x[i]) for i < count.
void expMany(const double* x, std::size_t count, double* out);

}  // namespace buoysim
