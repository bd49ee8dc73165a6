// Drag loading functions (eq. 15-18) at their ends.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/line/loading_functions.hpp"

namespace buoysim {
namespace {

TEST(LoadingFunctions, NormalIsZeroAlongAndOneAcross) {
  EXPECT_NEAR(normalLoading(1.0, 0.0), 0.0, 1e-12);
  EXPECT_NEAR(normalLoading(0.0, 1.0), 1.0, 1e-12);
  const double theta = 0.6;  // agrees with the trigonometric form in between
  EXPECT_NEAR(normalLoading(std::cos(theta), std::sin(theta)),
              0.5 - 0.1 * std::cos(theta) + 0.1 * std::sin(theta) - 0.4 * std::cos(2 * theta) -
                  0.011 * std::sin(2 * theta),
              1e-12);
}

TEST(LoadingFunctions, TangentialIsSmallAlongAndVanishesAcross) {
  EXPECT_NEAR(tangentialLoading(0.0), 0.02008, 1e-12);
  EXPECT_NEAR(tangentialLoading(std::numbers::pi / 2), 0.0, 1e-4);
  EXPECT_GE(tangentialLoading(std::numbers::pi / 2), 0.0);
}

}  // namespace
}  // namespace buoysim
