// The maxima of a signal per whole period of a periodic excitation (analysis/cycle_maxima) on
// hand-made signals whose cycle maxima are known, with larger values planted in the partial
// cycles at the window's ends and on the boundaries, where a wrong split would pick them up;
// and the period of a prescribed top's motion (analysis/top_motion_period).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "analysis/cycle_maxima.hpp"
#include "analysis/top_motion_period.hpp"

namespace buoysim {
namespace {

// Samples every 0.1 s from 0 to 10 s of a low baseline with spikes placed by hand.
struct Signal {
  std::vector<double> time_s, value;
  explicit Signal(double baseline) {
    for (int k = 0; k <= 100; ++k) {
      time_s.push_back(0.1 * k);
      value.push_back(baseline);
    }
  }
  void spike(double at_s, double height) { value.at(static_cast<std::size_t>(std::lround(at_s / 0.1))) = height; }
};

// Period 2 s, window 1-9.5 s: the whole cycles are [2, 4), [4, 6) and [6, 8); [1, 2) and
// [8, 9.5] are partial.
Signal plantedSignal() {
  Signal signal(1.0);
  signal.spike(1.5, 100.0);  // in the partial first cycle
  signal.spike(8.0, 200.0);  // on the boundary: the start of the partial last cycle
  signal.spike(9.0, 300.0);  // in the partial last cycle
  signal.spike(2.0, 10.0);   // on the boundary: the start of the first whole cycle
  signal.spike(3.9, 5.0);
  signal.spike(5.3, 20.0);
  signal.spike(5.4, 20.0);   // the same maximum again: the first sample at it is reported
  signal.spike(6.7, 30.0);
  return signal;
}

TEST(CycleMaxima, WholeCyclesOnlyWithTheirMaximaAndTimes) {
  const Signal signal = plantedSignal();
  const CycleMaxima cycles = cycleMaxima(signal.time_s, signal.value, 2.0, TimeWindow{1.0, 9.5});
  ASSERT_EQ(cycles.count(), 3u);
  EXPECT_EQ(cycles.period_s, 2.0);
  const double starts[] = {2.0, 4.0, 6.0}, maxima[] = {10.0, 20.0, 30.0}, times[] = {2.0, 5.3, 6.7};
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_NEAR(cycles.start_s[c], starts[c], 1e-12) << c;
    EXPECT_EQ(cycles.maximum[c], maxima[c]) << c;
    EXPECT_NEAR(cycles.maximumTime_s[c], times[c], 1e-12) << c;
  }
  EXPECT_DOUBLE_EQ(cycles.meanMaximum(), 20.0);
}

// A window that ends on a cycle boundary keeps that cycle; the sample on the end itself
// starts the next one and is not in it.
TEST(CycleMaxima, AWindowEndingOnABoundaryKeepsTheLastWholeCycle) {
  const Signal signal = plantedSignal();
  const CycleMaxima cycles = cycleMaxima(signal.time_s, signal.value, 2.0, TimeWindow{2.0, 8.0});
  ASSERT_EQ(cycles.count(), 3u);
  EXPECT_EQ(cycles.maximum.front(), 10.0);
  EXPECT_EQ(cycles.maximum.back(), 30.0);  // not the 200 at t = 8 s
}

// The cycles are periods of the motion counted from its origin, not from the window's start.
TEST(CycleMaxima, CyclesAreCountedFromTheMotionsOrigin) {
  const Signal signal = plantedSignal();
  const CycleMaxima cycles = cycleMaxima(signal.time_s, signal.value, 2.0, TimeWindow{1.0, 9.5}, 1.5);
  // [1.5, 3.5), [3.5, 5.5), [5.5, 7.5) and [7.5, 9.5), which ends with the window: the 100 at
  // 1.5 s is in the first, the 10 at 2 s in it too; the 300 at 9 s in the last.
  ASSERT_EQ(cycles.count(), 4u);
  const double starts[] = {1.5, 3.5, 5.5, 7.5}, maxima[] = {100.0, 20.0, 30.0, 300.0};
  for (std::size_t c = 0; c < 4; ++c) {
    EXPECT_NEAR(cycles.start_s[c], starts[c], 1e-12) << c;
    EXPECT_EQ(cycles.maximum[c], maxima[c]) << c;
  }
}

TEST(CycleMaxima, AWindowShorterThanAPeriodHasNoCycleAndNoMean) {
  const Signal signal = plantedSignal();
  const CycleMaxima cycles = cycleMaxima(signal.time_s, signal.value, 2.0, TimeWindow{2.5, 4.4});
  EXPECT_EQ(cycles.count(), 0u);
  EXPECT_TRUE(std::isnan(cycles.meanMaximum()));
}

TEST(CycleMaxima, ACycleWithoutASampleIsLeftOut) {
  const std::vector<double> time_s{0.5, 2.5, 6.5}, value{1.0, 2.0, 3.0};
  const CycleMaxima cycles = cycleMaxima(time_s, value, 1.0, TimeWindow{0.0, 7.0});
  ASSERT_EQ(cycles.count(), 3u);
  EXPECT_NEAR(cycles.start_s[1], 2.0, 1e-12);
  EXPECT_NEAR(cycles.start_s[2], 6.0, 1e-12);
}

TEST(CycleMaxima, RejectsBadInput) {
  const std::vector<double> time_s{0.0, 1.0}, value{1.0, 2.0}, shorter{1.0}, backwards{1.0, 0.0};
  EXPECT_THROW(cycleMaxima(time_s, shorter, 1.0, TimeWindow{0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(cycleMaxima(time_s, value, 0.0, TimeWindow{0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(cycleMaxima(time_s, value, NAN, TimeWindow{0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(cycleMaxima(backwards, value, 1.0, TimeWindow{0.0, 1.0}), std::invalid_argument);
}

TopDef sinusoidTop(double periodX_s, double periodZ_s) {
  TopDef top;
  top.type = TopType::Prescribed;
  top.motion = TopMotionType::Sinusoid;
  top.x = {0.4, periodX_s, 90.0};
  top.z = {0.4, periodZ_s, 0.0};
  return top;
}

TEST(TopMotionPeriod, ASinusoidWhoseMovingAxesShareAPeriodHasIt) {
  EXPECT_EQ(periodicTopMotionPeriod_s(sinusoidTop(2.5, 2.5)), 2.5);
  TopDef stillZ = sinusoidTop(2.5, 7.0);
  stillZ.z.amplitude_m = 0.0;  // a still axis' period does not count
  EXPECT_EQ(periodicTopMotionPeriod_s(stillZ), 2.5);
}

TEST(TopMotionPeriod, NoneForDifferentPeriodsNoMotionOrAnotherTop) {
  EXPECT_FALSE(periodicTopMotionPeriod_s(sinusoidTop(2.5, 3.0)));
  TopDef still = sinusoidTop(2.5, 2.5);
  still.x.amplitude_m = still.z.amplitude_m = 0.0;
  EXPECT_FALSE(periodicTopMotionPeriod_s(still));
  TopDef table = sinusoidTop(2.5, 2.5);
  table.motion = TopMotionType::Table;
  EXPECT_FALSE(periodicTopMotionPeriod_s(table));
  EXPECT_FALSE(periodicTopMotionPeriod_s(TopDef{}));  // a free buoy
}

}  // namespace
}  // namespace buoysim
