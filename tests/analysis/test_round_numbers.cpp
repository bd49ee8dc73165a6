// The 1-2-5 series of scale bars and ticks, and 2.5 for limits.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "analysis/round_numbers.hpp"

namespace buoysim {
namespace {

TEST(RoundNumbers, AtMostIsTheLargestOneTwoOrFiveBelow) {
  EXPECT_DOUBLE_EQ(roundNumberAtMost(140.0), 100.0);
  EXPECT_DOUBLE_EQ(roundNumberAtMost(199.9), 100.0);
  EXPECT_DOUBLE_EQ(roundNumberAtMost(200.0), 200.0);
  EXPECT_DOUBLE_EQ(roundNumberAtMost(4.9), 2.0);
  EXPECT_DOUBLE_EQ(roundNumberAtMost(7.0), 5.0);
  EXPECT_DOUBLE_EQ(roundNumberAtMost(0.031), 0.02);
  for (double value = 1e-3; value < 1e4; value *= 1.37) {
    const double round = roundNumberAtMost(value);
    EXPECT_LE(round, value);
    EXPECT_GT(round, 0.4 * value);  // the next one up (x2 or x2.5) would pass value
  }
  EXPECT_EQ(roundNumberAtMost(0.0), 0.0);
  EXPECT_EQ(roundNumberAtMost(-3.0), 0.0);
  EXPECT_EQ(roundNumberAtMost(std::numeric_limits<double>::quiet_NaN()), 0.0);
}

TEST(RoundNumbers, AtLeastIsTheSmallestAbove) {
  EXPECT_DOUBLE_EQ(roundNumberAtLeast(140.0), 200.0);
  EXPECT_DOUBLE_EQ(roundNumberAtLeast(200.0), 200.0);
  EXPECT_DOUBLE_EQ(roundNumberAtLeast(201.0), 500.0);
  EXPECT_DOUBLE_EQ(roundNumberAtLeast(201.0, true), 250.0);
  EXPECT_DOUBLE_EQ(roundNumberAtLeast(600.0), 1000.0);
  EXPECT_DOUBLE_EQ(roundNumberAtLeast(0.7, true), 1.0);
  for (double value = 1e-3; value < 1e4; value *= 1.37) {
    for (const bool withTwoAndAHalf : {false, true}) {
      const double round = roundNumberAtLeast(value, withTwoAndAHalf);
      EXPECT_GE(round, value);
      EXPECT_LE(round, 2.5 * value);
      const double mantissa = round / std::pow(10.0, std::floor(std::log10(round) + 1e-12));
      EXPECT_TRUE(std::abs(mantissa - 1.0) < 1e-9 || std::abs(mantissa - 2.0) < 1e-9 ||
                  std::abs(mantissa - 5.0) < 1e-9 || (withTwoAndAHalf && std::abs(mantissa - 2.5) < 1e-9))
          << round;
    }
  }
  EXPECT_EQ(roundNumberAtLeast(-1.0), 0.0);
}

}  // namespace
}  // namespace buoysim
