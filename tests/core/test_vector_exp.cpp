// The vector exponentials of an irregular sea's depth factors (core/vector_exp.hpp) against
// the C library's: within 2 ulp over the arguments a sea meets (-k Z and -2 k (h - Z) down to
// the limit, and small positive ones), exact at 0, and the C library beyond the limit.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/sea/simd/vector_exp.hpp"

namespace buoysim {
namespace {

double ulps(double a, double b) { return std::abs(a - b) / (std::nextafter(b, 2.0 * b) - b); }

TEST(VectorExp, AgreesWithTheLibraryWithinTwoUlp) {
  std::mt19937_64 random(11);
  for (double range : {1e-3, 0.5, 5.0, 60.0, kVectorExpLimit}) {
    std::uniform_real_distribution<double> argument(-range, range);
    std::vector<double> x(20001), out(x.size());
    for (double& a : x) a = argument(random);
    expMany(x.data(), x.size(), out.data());
    for (size_t i = 0; i < x.size(); ++i)
      ASSERT_LE(ulps(out[i], std::exp(x[i])), 2.0) << "exp(" << x[i] << ") = " << out[i] << " against " << std::exp(x[i]);
  }
  const std::vector<double> special = {0.0, -0.0, std::log(2.0), -std::log(2.0), 1.0, -kVectorExpLimit};
  std::vector<double> out(special.size());
  expMany(special.data(), special.size(), out.data());
  EXPECT_EQ(out[0], 1.0);
  EXPECT_EQ(out[1], 1.0);
  for (size_t i = 2; i < special.size(); ++i) EXPECT_LE(ulps(out[i], std::exp(special[i])), 2.0) << special[i];
}

TEST(VectorExp, FarArgumentsAndNaNGoToTheLibrary) {
  const std::vector<double> x = {-0.5, -800.0, 1.0, -1e4};
  std::vector<double> out(x.size());
  expMany(x.data(), x.size(), out.data());
  for (size_t i = 0; i < x.size(); ++i) EXPECT_EQ(out[i], std::exp(x[i])) << x[i];
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double result = 0.0;
  expMany(&nan, 1, &result);
  EXPECT_TRUE(std::isnan(result));
}

}  // namespace
}  // namespace buoysim
