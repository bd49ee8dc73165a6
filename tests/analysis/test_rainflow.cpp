// Rainflow counting (ASTM E1049-85 5.4.4) against counts made by hand: the standard's own
// worked example (its Fig. 6), histories whose cycles can be read off, a sinusoid of N periods,
// the residue rule on a history that closes no cycle, and the invariances a count must have
// (a constant offset, samples between the turning points, plateaus). The four-point method is
// checked against the three-point one on random histories.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "analysis/fatigue_input_error.hpp"
#include "analysis/rainflow.hpp"

namespace buoysim {
namespace {

constexpr RainflowMethod kBothMethods[] = {RainflowMethod::AstmThreePoint, RainflowMethod::FourPoint};

// Counts summed per range (a full cycle is two halves), as the standard tabulates them.
std::map<double, double> countsByRange(const std::vector<RainflowCycle>& cycles) {
  std::map<double, double> counts;
  for (const RainflowCycle& cycle : cycles) counts[cycle.range] += cycle.count;
  return counts;
}

std::map<std::pair<double, double>, double> countsByRangeAndMean(const std::vector<RainflowCycle>& cycles) {
  std::map<std::pair<double, double>, double> counts;
  for (const RainflowCycle& cycle : cycles) counts[{cycle.range, cycle.mean}] += cycle.count;
  return counts;
}

void expectCycle(const RainflowCycle& cycle, double range, double mean, double count) {
  EXPECT_EQ(cycle.range, range);
  EXPECT_EQ(cycle.mean, mean);
  EXPECT_EQ(cycle.count, count);
}

// ASTM E1049-85 Fig. 6: the history A..I and its rainflow count (Fig. 6(e) and the table
// beside it): range 3: 0.5, range 4: 1.5, range 6: 0.5, range 8: 1.0, range 9: 0.5.
const std::vector<double> kAstmFigure6{-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0};

TEST(Rainflow, AstmWorkedExampleTable) {
  const std::map<double, double> expected{{3.0, 0.5}, {4.0, 1.5}, {6.0, 0.5}, {8.0, 1.0}, {9.0, 0.5}};
  for (RainflowMethod method : kBothMethods) {
    const std::vector<RainflowCycle> cycles = rainflowCycles(kAstmFigure6, method);
    EXPECT_EQ(countsByRange(cycles), expected);
    EXPECT_EQ(totalCycleCount(cycles), 4.0);
  }
}

TEST(Rainflow, AstmWorkedExampleStepByStep) {
  // The standard's own sequence of events (5.4.4 rules 1-6), with each range's mean.
  const std::vector<RainflowCycle> cycles = rainflowCycles(kAstmFigure6);
  ASSERT_EQ(cycles.size(), 7u);
  expectCycle(cycles[0], 3.0, -0.5, 0.5);  // A-B, contains S: half, S moves to B
  expectCycle(cycles[1], 4.0, -1.0, 0.5);  // B-C, contains S: half, S moves to C
  expectCycle(cycles[2], 4.0, 1.0, 1.0);   // E-F: a full cycle, E and F discarded
  expectCycle(cycles[3], 8.0, 1.0, 0.5);   // C-D, contains S: half, S moves to D
  expectCycle(cycles[4], 9.0, 0.5, 0.5);   // rule 6: D-G
  expectCycle(cycles[5], 8.0, 0.0, 0.5);   //         G-H
  expectCycle(cycles[6], 6.0, 1.0, 0.5);   //         H-I
}

TEST(Rainflow, AClosedCycleInsideAHalfCycle) {
  // 0 -> 5 -> 2 -> 4 -> -3: the excursion 2-4 closes a cycle; the rest is 0-5 and 5-(-3).
  const std::vector<double> history{0.0, 5.0, 2.0, 4.0, -3.0};
  for (RainflowMethod method : kBothMethods) {
    const std::vector<RainflowCycle> cycles = rainflowCycles(history, method);
    const std::map<std::pair<double, double>, double> expected{{{2.0, 3.0}, 1.0}, {{5.0, 2.5}, 0.5}, {{8.0, 1.0}, 0.5}};
    EXPECT_EQ(countsByRangeAndMean(cycles), expected);
  }
}

TEST(Rainflow, NestedCyclesOfATwoLevelHistory) {
  // A large swing 0 -> 10 -> 0 with two small ones on its way up and one on its way down:
  // 0 3 1 6 4 10 7 9 0. Closed: 3-1 (range 2), 6-4 (2), 7-9 (2); left: 0-10 and 10-0, halves.
  const std::vector<double> history{0.0, 3.0, 1.0, 6.0, 4.0, 10.0, 7.0, 9.0, 0.0};
  for (RainflowMethod method : kBothMethods) {
    const std::vector<RainflowCycle> cycles = rainflowCycles(history, method);
    const std::map<std::pair<double, double>, double> expected{
        {{2.0, 2.0}, 1.0}, {{2.0, 5.0}, 1.0}, {{2.0, 8.0}, 1.0}, {{10.0, 5.0}, 1.0}};
    EXPECT_EQ(countsByRangeAndMean(cycles), expected);
    EXPECT_EQ(totalCycleCount(cycles), 4.0);
  }
}

TEST(Rainflow, ResidueOfADivergingConvergingHistoryIsAllHalfCycles) {
  // Each swing larger than the last, then each smaller: no range is ever enclosed by its
  // neighbours, so nothing closes and every range is a half cycle of the residue (rule 6).
  const std::vector<double> history{0.0, 1.0, -2.0, 3.0, -4.0, 3.0, -2.0, 1.0, 0.0};
  for (RainflowMethod method : kBothMethods) {
    const std::vector<RainflowCycle> cycles = rainflowCycles(history, method);
    ASSERT_EQ(cycles.size(), 8u);
    for (const RainflowCycle& cycle : cycles) EXPECT_EQ(cycle.count, 0.5);
    const std::map<double, double> expected{{1.0, 1.0}, {3.0, 1.0}, {5.0, 1.0}, {7.0, 1.0}};
    EXPECT_EQ(countsByRange(cycles), expected);
  }
  // The four-point residue is the history itself, in order.
  const std::vector<RainflowCycle> residue = rainflowCycles(history, RainflowMethod::FourPoint);
  for (std::size_t i = 0; i < residue.size(); ++i) {
    EXPECT_EQ(residue[i].range, std::abs(history[i + 1] - history[i]));
    EXPECT_EQ(residue[i].mean, 0.5 * (history[i + 1] + history[i]));
  }
}

std::vector<double> sampled(double mean, double amplitude, double phase, int periods, int samplesPerPeriod) {
  std::vector<double> x;
  const int samples = periods * samplesPerPeriod;
  for (int i = 0; i <= samples; ++i) {
    const double angle = 2.0 * std::numbers::pi * static_cast<double>(i) / samplesPerPeriod + phase;
    x.push_back(mean - amplitude * std::cos(angle));
  }
  return x;
}

TEST(Rainflow, ASinusoidOfNPeriodsFromTroughToTroughIsNCyclesOfItsRange) {
  // 5000 - 800 cos(2 pi t / T) over 37 periods, 40 samples a period (the troughs and crests
  // fall on samples): 37 cycles of range 1600 about the mean 5000.
  const std::vector<double> x = sampled(5000.0, 800.0, 0.0, 37, 40);
  for (RainflowMethod method : kBothMethods) {
    const std::vector<RainflowCycle> cycles = rainflowCycles(x, method);
    EXPECT_DOUBLE_EQ(totalCycleCount(cycles), 37.0);
    for (const RainflowCycle& cycle : cycles) {
      EXPECT_NEAR(cycle.range, 1600.0, 1e-9);
      EXPECT_NEAR(cycle.mean, 5000.0, 1e-9);
    }
  }
}

TEST(Rainflow, ASinusoidFromItsMeanLeavesTwoQuarterSwingsAsHalves) {
  // sin over 12 periods from 0: turning points 0, 1, -1, ..., 1, -1, 0. The 23 ranges 1 <-> -1
  // are 11.5 cycles of range 2; 0 -> 1 and -1 -> 0 are two halves of range 1.
  std::vector<double> x;
  for (int i = 0; i <= 12 * 40; ++i) x.push_back(std::sin(2.0 * std::numbers::pi * i / 40.0));
  for (RainflowMethod method : kBothMethods) {
    const std::vector<RainflowCycle> cycles = rainflowCycles(x, method);
    std::map<double, double> rounded;
    for (const RainflowCycle& cycle : cycles) rounded[std::round(cycle.range * 1e6) / 1e6] += cycle.count;
    const std::map<double, double> expected{{1.0, 1.0}, {2.0, 11.5}};
    EXPECT_EQ(rounded, expected);
  }
}

std::vector<double> randomHistory(unsigned seed, int count, bool integers) {
  std::mt19937_64 generator(seed);
  std::normal_distribution<double> normal(0.0, 1000.0);
  std::uniform_int_distribution<int> levels(-6, 6);
  std::vector<double> x;
  for (int i = 0; i < count; ++i) x.push_back(integers ? static_cast<double>(levels(generator)) : normal(generator));
  return x;
}

TEST(Rainflow, AConstantOffsetMovesTheMeansOnly) {
  const std::vector<double> x = randomHistory(7, 500, false);
  std::vector<double> shifted = x;
  for (double& value : shifted) value += 12000.0;
  for (RainflowMethod method : kBothMethods) {
    const std::vector<RainflowCycle> original = rainflowCycles(x, method);
    const std::vector<RainflowCycle> moved = rainflowCycles(shifted, method);
    ASSERT_EQ(original.size(), moved.size());
    for (std::size_t i = 0; i < original.size(); ++i) {
      EXPECT_NEAR(moved[i].range, original[i].range, 1e-9);
      EXPECT_NEAR(moved[i].mean, original[i].mean + 12000.0, 1e-9);
      EXPECT_EQ(moved[i].count, original[i].count);
    }
  }
}

TEST(Rainflow, SamplesBetweenTheTurningPointsChangeNothing) {
  // A history of turning points, then the same with seven samples on each straight run
  // between them and a plateau of repeated values at every third turn.
  const std::vector<double> turning = turningPoints(randomHistory(11, 400, false));
  std::vector<double> dense{turning.front()};
  for (std::size_t i = 1; i < turning.size(); ++i) {
    for (int k = 1; k < 8; ++k) dense.push_back(turning[i - 1] + (turning[i] - turning[i - 1]) * k / 8.0);
    dense.push_back(turning[i]);
    if (i % 3 == 0) dense.insert(dense.end(), 4, turning[i]);
  }
  EXPECT_EQ(turningPoints(dense), turning);
  for (RainflowMethod method : kBothMethods) {
    const std::vector<RainflowCycle> sparse = rainflowCycles(turning, method);
    const std::vector<RainflowCycle> fine = rainflowCycles(dense, method);
    ASSERT_EQ(sparse.size(), fine.size());
    for (std::size_t i = 0; i < sparse.size(); ++i) {
      EXPECT_EQ(fine[i].range, sparse[i].range);
      EXPECT_EQ(fine[i].mean, sparse[i].mean);
      EXPECT_EQ(fine[i].count, sparse[i].count);
    }
  }
}

TEST(Rainflow, TurningPointsOfPlateausAndRepeatedValues) {
  EXPECT_EQ(turningPoints(std::vector<double>{0, 0, 1, 1, 1, 0, 0, -1, -1, 0}), (std::vector<double>{0, 1, -1, 0}));
  EXPECT_EQ(turningPoints(std::vector<double>{2, 2, 2}), (std::vector<double>{2}));
  EXPECT_EQ(turningPoints(std::vector<double>{1, 2, 3, 3, 4, 2}), (std::vector<double>{1, 4, 2}));
  EXPECT_TRUE(turningPoints(std::vector<double>{}).empty());
  EXPECT_TRUE(rainflowCycles(std::vector<double>{}).empty());
  EXPECT_TRUE(rainflowCycles(std::vector<double>{5.0}).empty());
  EXPECT_TRUE(rainflowCycles(std::vector<double>{5.0, 5.0, 5.0}).empty());
  // Two distinct values: one half cycle.
  const std::vector<RainflowCycle> one = rainflowCycles(std::vector<double>{1.0, 1.0, 4.0});
  ASSERT_EQ(one.size(), 1u);
  expectCycle(one[0], 3.0, 2.5, 0.5);
}

TEST(Rainflow, TiesAreCountedAsTheStandardsGreaterOrEqual) {
  // 0 10 0 10 0: equal ranges. The three-point rules count four halves (each range contains
  // the moving start); the four-point method closes the middle cycle and leaves two halves.
  // Both: two cycles of range 10 about 5.
  const std::vector<double> history{0.0, 10.0, 0.0, 10.0, 0.0};
  const std::vector<RainflowCycle> three = rainflowCycles(history, RainflowMethod::AstmThreePoint);
  const std::vector<RainflowCycle> four = rainflowCycles(history, RainflowMethod::FourPoint);
  EXPECT_EQ(three.size(), 4u);
  EXPECT_EQ(four.size(), 3u);
  const std::map<std::pair<double, double>, double> expected{{{10.0, 5.0}, 2.0}};
  EXPECT_EQ(countsByRangeAndMean(three), expected);
  EXPECT_EQ(countsByRangeAndMean(four), expected);
  // -5 10 0 10: X = |10 - 0| equals Y = |0 - 10|, and X >= Y (rule 3b) closes 10-0 as a full
  // cycle at once; -5-10 is left, a half.
  const std::vector<RainflowCycle> closed = rainflowCycles(std::vector<double>{-5.0, 10.0, 0.0, 10.0});
  ASSERT_EQ(closed.size(), 2u);
  expectCycle(closed[0], 10.0, 5.0, 1.0);
  expectCycle(closed[1], 15.0, 2.5, 0.5);
}

TEST(RainflowMethods, AgreeOnRandomHistories) {
  // Real-valued (no ties) and on 13 levels (many ties): the same counts per range and mean.
  for (unsigned seed = 1; seed <= 40; ++seed) {
    for (bool integers : {false, true}) {
      const std::vector<double> x = randomHistory(seed, 300, integers);
      EXPECT_EQ(countsByRangeAndMean(rainflowCycles(x, RainflowMethod::AstmThreePoint)),
                countsByRangeAndMean(rainflowCycles(x, RainflowMethod::FourPoint)))
          << "seed " << seed << (integers ? " on levels" : "");
    }
  }
}

TEST(Rainflow, ASampleThatIsNotFiniteIsRefusedByIndex) {
  const std::vector<double> x{1.0, 2.0, std::nan(""), 0.0};
  try {
    rainflowCycles(x);
    FAIL() << "a NaN sample was counted";
  } catch (const FatigueInputError& error) {
    EXPECT_EQ(error.quantity(), "sample");
    EXPECT_NE(std::string(error.what()).find("sample 2 is not finite"), std::string::npos) << error.what();
  }
  EXPECT_THROW(turningPoints(std::vector<double>{0.0, INFINITY}), FatigueInputError);
}

}  // namespace
}  // namespace buoysim
