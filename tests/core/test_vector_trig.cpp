// The vector sines and cosines of an irregular sea's phases (core/vector_trig.hpp) against
// the C library's: within 2 ulp over the angles a sea meets (phases of k x and omega t up to
// a storm's hours), exact at the quadrant points, and the C library itself beyond the limit.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "core/sea/simd/vector_trig.hpp"

namespace buoysim {
namespace {

// |a - b| in units of the last place of b (or of the smallest normal near zero).
double ulps(double a, double b) {
  const double scale = std::max(std::abs(b), 1e-300);
  return std::abs(a - b) / (std::nextafter(scale, 2.0 * scale + 1.0) - scale);
}

void expectCloseToLibrary(const std::vector<double>& angles, double maxUlps, double maxAbsolute) {
  std::vector<double> s(angles.size()), c(angles.size());
  sinCosMany(angles.data(), angles.size(), s.data(), c.data());
  for (size_t i = 0; i < angles.size(); ++i) {
    const double x = angles[i];
    // An error in the last place relative to the value, or an absolute one near the zeros.
    EXPECT_TRUE(ulps(s[i], std::sin(x)) <= maxUlps || std::abs(s[i] - std::sin(x)) <= maxAbsolute)
        << "sin(" << x << ") = " << s[i] << " against " << std::sin(x);
    EXPECT_TRUE(ulps(c[i], std::cos(x)) <= maxUlps || std::abs(c[i] - std::cos(x)) <= maxAbsolute)
        << "cos(" << x << ") = " << c[i] << " against " << std::cos(x);
  }
}

TEST(VectorTrig, AgreesWithTheLibraryOverASeasPhases) {
  std::mt19937_64 random(7);
  for (double range : {1.0, 10.0, 1.0e3, 1.0e5, kVectorTrigLimit_rad}) {
    std::uniform_real_distribution<double> angle(-range, range);
    std::vector<double> angles(20001);
    for (double& a : angles) a = angle(random);
    // Absolute error: the reduction's, |q| ulp(pi/2 tail), grows with the angle.
    expectCloseToLibrary(angles, 2.0, 4e-16 * std::max(1.0, range / 1e3));
  }
}

TEST(VectorTrig, QuadrantPointsAndSigns) {
  const double halfPi = std::numbers::pi / 2;
  std::vector<double> angles;
  for (int q = -8; q <= 8; ++q)
    for (double offset : {-1e-9, 0.0, 1e-9, 0.3, -0.3, halfPi / 2, -halfPi / 2}) angles.push_back(q * halfPi + offset);
  expectCloseToLibrary(angles, 2.0, 2e-16);
  std::vector<double> s(angles.size()), c(angles.size());
  sinCosMany(angles.data(), angles.size(), s.data(), c.data());
  for (size_t i = 0; i < angles.size(); ++i) EXPECT_NEAR(s[i] * s[i] + c[i] * c[i], 1.0, 4e-16);
  const double zero = 0.0;
  double s0 = 1.0, c0 = 0.0;
  sinCosMany(&zero, 1, &s0, &c0);
  EXPECT_EQ(s0, 0.0);
  EXPECT_EQ(c0, 1.0);
}

TEST(VectorTrig, FarAnglesAndNaNGoToTheLibrary) {
  const std::vector<double> angles = {0.5, 3.0 * kVectorTrigLimit_rad, -1e15, 2.0};
  std::vector<double> s(angles.size()), c(angles.size());
  sinCosMany(angles.data(), angles.size(), s.data(), c.data());
  for (size_t i = 0; i < angles.size(); ++i) {
    EXPECT_EQ(s[i], std::sin(angles[i]));
    EXPECT_EQ(c[i], std::cos(angles[i]));
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  sinCosMany(&nan, 1, s.data(), c.data());
  EXPECT_TRUE(std::isnan(s[0]) && std::isnan(c[0]));
}

}  // namespace
}  // namespace buoysim
