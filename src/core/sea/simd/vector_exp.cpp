#include "core/sea/simd/vector_exp.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

#include "core/sea/simd/instruction_clones.hpp"

namespace buoysim {

namespace {

constexpr double kInverseLn2 = 1.44269504088896338700e+00;
// ln 2 = kLn2High + kLn2Low, the first with trailing zero bits so that n kLn2High is exact
// for |n| < 2^11 (fdlibm's split).
constexpr double kLn2High = 6.93147180369123816490e-01;
constexpr double kLn2Low = 1.90821492927058770002e-10;
constexpr double kRoundingShift = 6755399441055744.0;  // 1.5 * 2^52: rounds to an integer

constexpr double f(int n) { return n <= 1 ? 1.0 : f(n - 1) * n; }
constexpr double kE2 = 1.0 / f(2), kE3 = 1.0 / f(3), kE4 = 1.0 / f(4), kE5 = 1.0 / f(5), kE6 = 1.0 / f(6),
                 kE7 = 1.0 / f(7), kE8 = 1.0 / f(8), kE9 = 1.0 / f(9), kE10 = 1.0 / f(10), kE11 = 1.0 / f(11),
                 kE12 = 1.0 / f(12), kE13 = 1.0 / f(13);

}  // namespace

BUOYSIM_CLONES
void expMany(const double* x, std::size_t count, double* out) {
  std::uint64_t outside = 0;  // an integer count, so that the check vectorises
  for (std::size_t i = 0; i < count; ++i) outside += !(std::abs(x[i]) <= kVectorExpLimit);
  if (outside != 0) {  // NaN or far out: the C library
    for (std::size_t i = 0; i < count; ++i) out[i] = std::exp(x[i]);
    return;
  }
  for (std::size_t i = 0; i < count; ++i) {
    const double shifted = x[i] * kInverseLn2 + kRoundingShift;
    const double n = shifted - kRoundingShift;
    // n as an integer: the low bits of the shifted double, less the shift's 2^51.
    const std::uint64_t nBits = std::bit_cast<std::uint64_t>(shifted) - std::bit_cast<std::uint64_t>(kRoundingShift);
    const double r = (x[i] - n * kLn2High) - n * kLn2Low;
    const double p =
        1.0 + r * (1.0 + r * (kE2 + r * (kE3 + r * (kE4 + r * (kE5 + r * (kE6 + r * (kE7 + r * (kE8 + r * (kE9 + r * (kE10 + r * (kE11 + r * (kE12 + r * kE13))))))))))));
    out[i] = std::bit_cast<double>(std::bit_cast<std::uint64_t>(p) + (nBits << 52));
  }
}

}  // namespace buoysim
