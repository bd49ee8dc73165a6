// Sines and cosines of many angles at once, for an irregular sea's per-component phases
// (IrregularSea: the time phases on each right-hand side, the anchors' horizontal phases,
// the elevation at a point). Within 2 ulp of the C library's, and a function of the angle
// alone: the same bits on every machine and instruction set (one fixed sequence of IEEE
// operations, no fused multiply-adds), so seeded seas stay byte-reproducible; and in loops
// that vectorise (the C library's sin and cos are one call per angle).
//
// Method: q = the nearest integer to x / (pi/2); r = x - q pi/2 in three parts (Cody and
// Waite), exact for |q| < 2^20; the Taylor series of sin r to r^17 and cos r to r^18 on
// |r| <= pi/4 (remainders below 1e-19); the quadrant q mod 4 picks and signs them.
#pragma once

#include <cstddef>

namespace buoysim {

// The largest |angle| the reduction is exact for; larger angles go to the C library.
inline constexpr double kVectorTrigLimit_rad = 1.0e6;

// sin_out[i] = sin(angle[i]), cos_out[i] = cos(angle[i]) for i < count.
void sinCosMany(const double* angle_rad, std::size_t count, double* sin_out, double* cos_out);

}  // namespace buoysim
