#include "core/sea/simd/vector_trig.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

#include "core/sea/simd/instruction_clones.hpp"

namespace buoysim {

namespace {

constexpr double kTwoOverPi = 0.63661977236758134308;
// pi/2 = kHalfPi1 + kHalfPi2 + kHalfPi3: the first two with 33 significant bits, so q times
// them is exact for |q| < 2^20 (fdlibm's split of pi/2).
constexpr double kHalfPi1 = 1.57079632673412561417e+00;
constexpr double kHalfPi2 = 6.07710050630396597660e-11;
constexpr double kHalfPi3 = 2.02226624871116645580e-21;
// Adding 1.5 * 2^52 rounds a double of magnitude < 2^51 to an integer, held in the low bits.
constexpr double kRoundingShift = 6755399441055744.0;

// 1/n! for the series.
constexpr double f(int n) { return n <= 1 ? 1.0 : f(n - 1) * n; }
constexpr double kS3 = -1.0 / f(3), kS5 = 1.0 / f(5), kS7 = -1.0 / f(7), kS9 = 1.0 / f(9), kS11 = -1.0 / f(11),
                 kS13 = 1.0 / f(13), kS15 = -1.0 / f(15), kS17 = 1.0 / f(17);
constexpr double kC4 = 1.0 / f(4), kC6 = -1.0 / f(6), kC8 = 1.0 / f(8), kC10 = -1.0 / f(10), kC12 = 1.0 / f(12),
                 kC14 = -1.0 / f(14), kC16 = 1.0 / f(16), kC18 = -1.0 / f(18);

}  // namespace

BUOYSIM_CLONES
void sinCosMany(const double* angle_rad, std::size_t count, double* sin_out, double* cos_out) {
  std::uint64_t outside = 0;  // an integer count, so that the check vectorises
  for (std::size_t i = 0; i < count; ++i) outside += !(std::abs(angle_rad[i]) <= kVectorTrigLimit_rad);
  if (outside != 0) {  // NaN or far out: the C library, angle by angle
    for (std::size_t i = 0; i < count; ++i) {
      sin_out[i] = std::sin(angle_rad[i]);
      cos_out[i] = std::cos(angle_rad[i]);
    }
    return;
  }
  for (std::size_t i = 0; i < count; ++i) {
    const double x = angle_rad[i];
    const double shifted = x * kTwoOverPi + kRoundingShift;
    const std::uint64_t quadrant = std::bit_cast<std::uint64_t>(shifted) & 3u;  // q mod 4
    const double q = shifted - kRoundingShift;
    const double r = ((x - q * kHalfPi1) - q * kHalfPi2) - q * kHalfPi3;
    const double r2 = r * r;
    const double s =
        r + r * r2 * (kS3 + r2 * (kS5 + r2 * (kS7 + r2 * (kS9 + r2 * (kS11 + r2 * (kS13 + r2 * (kS15 + r2 * kS17)))))));
    const double c = 1.0 - 0.5 * r2 +
                     r2 * r2 * (kC4 + r2 * (kC6 + r2 * (kC8 + r2 * (kC10 + r2 * (kC12 + r2 * (kC14 + r2 * (kC16 + r2 * kC18)))))));
    // sin(r + q pi/2), cos(r + q pi/2) for q mod 4 = 0, 1, 2, 3: (s, c), (c, -s), (-s, -c), (-c, s):
    // picked and signed with integer masks on the bits, which vectorise (branches would not).
    const std::uint64_t swap = 0 - (quadrant & 1u);  // all ones for odd q
    const std::uint64_t sBits = std::bit_cast<std::uint64_t>(s), cBits = std::bit_cast<std::uint64_t>(c);
    const std::uint64_t sinBits = (cBits & swap) | (sBits & ~swap);
    const std::uint64_t cosBits = (sBits & swap) | (cBits & ~swap);
    sin_out[i] = std::bit_cast<double>(sinBits ^ ((quadrant & 2u) << 62));
    cos_out[i] = std::bit_cast<double>(cosBits ^ (((quadrant + 1u) & 2u) << 62));
  }
}

}  // namespace buoysim
