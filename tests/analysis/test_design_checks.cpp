// The design checks of an assessment (analysis/checks/): each against a record written by hand
// and a number computed by hand here, with the criterion met just inside and missed just
// outside its edge, and where the governing value occurs (run, segment, element, time).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "analysis/checks/anchor_checks.hpp"
#include "analysis/checks/buoy_checks.hpp"
#include "analysis/checks/check_verdict.hpp"
#include "analysis/checks/fatigue_check.hpp"
#include "analysis/checks/line_tension_check.hpp"

namespace buoysim {
namespace {

// A record of n samples at 1 s, every series zero.
MooringRecord recordOf(std::size_t samples, std::size_t elements = 1) {
  MooringRecord record;
  record.sampleInterval_s = 1.0;
  for (std::size_t i = 0; i < samples; ++i) record.time_s.push_back(static_cast<double>(i));
  record.elementTension_N.assign(elements, std::vector<double>(samples, 0.0));
  record.anchorHorizontal_N.assign(samples, 0.0);
  record.anchorUpward_N.assign(samples, 0.0);
  record.groundedLength_m.assign(samples, 0.0);
  record.buoyX_m.assign(samples, 0.0);
  record.buoyY_m.assign(samples, 0.0);
  record.freeboard_m.assign(samples, 1.0);
  return record;
}

TEST(CheckVerdict, TheLimitItselfPassesAndTheMarginIsRelative) {
  const CriterionVerdict atFive = verdictOf(5.0, CriterionSense::AtLeast, 5.0);
  EXPECT_TRUE(atFive.pass);
  EXPECT_EQ(atFive.margin, 0.0);
  const CriterionVerdict six = verdictOf(6.0, CriterionSense::AtLeast, 5.0);
  EXPECT_DOUBLE_EQ(six.margin, 0.2);
  const CriterionVerdict far = verdictOf(30.0, CriterionSense::AtMost, 25.0);
  EXPECT_FALSE(far.pass);
  EXPECT_DOUBLE_EQ(far.margin, -0.2);
  const CriterionVerdict none = verdictOf(0.01, CriterionSense::AtMost, 0.0);  // a limit of 0: the difference
  EXPECT_FALSE(none.pass);
  EXPECT_DOUBLE_EQ(none.margin, -0.01);
  EXPECT_THROW(verdictOf(std::nan(""), CriterionSense::AtLeast, 1.0), std::invalid_argument);
}

// Two segments: elements 0 and 1 in segment 0, element 2 in segment 1. The second run pulls
// element 1 to 1000 N at t = 2 s: segment 0's factor is its strength over 1000 N.
TEST(LineSafety, StrengthOverTheLargestTensionOfAnyElementInAnyRun) {
  const std::vector<int> segmentOf{0, 0, 1};
  MooringRecord calm = recordOf(4, 3);
  calm.elementTension_N = {{500, 600, 550, 500}, {400, 700, 650, 600}, {100, 200, 150, 100}};
  MooringRecord rough = recordOf(4, 3);
  rough.elementTension_N = {{500, 900, 950, 500}, {400, 800, 1000, 600}, {100, 300, 250, 100}};
  const std::vector<std::vector<SegmentTensionExtreme>> runs{segmentTensionExtremes(calm, segmentOf, 2, 3600.0),
                                                             segmentTensionExtremes(rough, segmentOf, 2, 3600.0)};
  // 5000.5 N / 1000 N = 5.0005 >= 5; 4999.5 N / 1000 N = 4.9995 < 5. Segment 1: 2000 N / 300 N = 6.67.
  const std::vector<double> inside{5000.5, 2000.0};
  const LineSafety pass = checkLineSafety(runs, inside, 5.0, LineTensionStatistic::Max);
  ASSERT_EQ(pass.segments.size(), 2u);
  EXPECT_TRUE(pass.segments[0].verdict.pass);
  EXPECT_DOUBLE_EQ(pass.segments[0].verdict.value, 5.0005);
  EXPECT_EQ(pass.segments[0].where.run, 1);
  EXPECT_EQ(pass.segments[0].where.segment, 0);
  EXPECT_EQ(pass.segments[0].where.element, 1);
  EXPECT_EQ(pass.segments[0].where.time_s, 2.0);
  EXPECT_DOUBLE_EQ(pass.segments[1].verdict.value, 2000.0 / 300.0);
  EXPECT_EQ(pass.governing.where.segment, 0);  // the least margin: 1e-4 against 0.33
  const std::vector<double> outside{4999.5, 2000.0};
  const LineSafety fail = checkLineSafety(runs, outside, 5.0, LineTensionStatistic::Max);
  EXPECT_FALSE(fail.segments[0].verdict.pass);
  EXPECT_FALSE(fail.governing.verdict.pass);
  EXPECT_TRUE(fail.segments[1].verdict.pass);
}

// T = 1000 + 100 sin(2 pi t / 10 + 0.3) N sampled at 0.5 s over 50 periods: mean 1000 N,
// sigma = 100 / sqrt(2) N, T_z = 10 s; over a 3 h storm the Rayleigh MPM is
// 1000 + 70.7107 sqrt(2 ln(10800 / 10)) = 1264.29 N.
TEST(LineSafety, MostProbableMaximumOfTheElementsOwnStatistics) {
  MooringRecord record;
  record.sampleInterval_s = 0.5;
  std::vector<double> tension;
  for (int i = 0; i < 1000; ++i) {
    const double t = 0.5 * i;
    record.time_s.push_back(t);
    tension.push_back(1000.0 + 100.0 * std::sin(2.0 * std::numbers::pi * t / 10.0 + 0.3));
  }
  record.elementTension_N = {tension};
  const std::vector<int> segmentOf{0};
  const std::vector<std::vector<SegmentTensionExtreme>> runs{segmentTensionExtremes(record, segmentOf, 1, 10800.0)};
  const double mpm_N = 1000.0 + 100.0 / std::sqrt(2.0) * std::sqrt(2.0 * std::log(1080.0));
  EXPECT_NEAR(runs[0][0].mostProbableMaximum_N, mpm_N, 1e-6 * mpm_N);
  EXPECT_NEAR(mpm_N, 1264.29, 0.01);
  const std::vector<double> justInside{5.0 * mpm_N * (1.0 + 1e-6)};
  const std::vector<double> justOutside{5.0 * mpm_N * (1.0 - 1e-6)};
  EXPECT_TRUE(checkLineSafety(runs, justInside, 5.0, LineTensionStatistic::MostProbableMaximum).governing.verdict.pass);
  EXPECT_FALSE(checkLineSafety(runs, justOutside, 5.0, LineTensionStatistic::MostProbableMaximum).governing.verdict.pass);
}

// A sinker of submerged weight 10 kN on friction 0.6 holds 6 kN: 1.5 against a pull of 4 kN.
TEST(SinkerHolding, FrictionTimesTheWeightLeftOverTheHorizontalPull) {
  MooringRecord record = recordOf(3);
  record.anchorHorizontal_N = {1000.0, 3999.0, 2000.0};
  const AnchorLoadSummary inside = summariseAnchorLoads(record, 10000.0, 0.6, 1.0);
  EXPECT_DOUBLE_EQ(inside.leastHolding, 6000.0 / 3999.0);
  EXPECT_EQ(inside.leastHoldingTime_s, 1.0);
  record.anchorHorizontal_N[1] = 4001.0;
  const AnchorLoadSummary outside = summariseAnchorLoads(record, 10000.0, 0.6, 1.0);
  const std::vector<AnchorLoadSummary> runs{inside, outside};
  const CheckResult holding = checkSinkerHolding(runs, 1.5);
  EXPECT_FALSE(holding.verdict.pass);
  EXPECT_DOUBLE_EQ(holding.verdict.value, 6000.0 / 4001.0);
  EXPECT_EQ(holding.where.run, 1);
  EXPECT_EQ(holding.where.time_s, 1.0);
  EXPECT_TRUE(checkSinkerHolding(std::span(runs).first(1), 1.5).verdict.pass);
}

// The upward pull takes from the weight the friction acts on: 0.6 (10 kN - 2.5 kN) / 3 kN =
// 1.5, and a pull lifting all of it holds nothing.
TEST(SinkerHolding, TheUpwardPullLightensTheSinker) {
  MooringRecord record = recordOf(2);
  record.anchorHorizontal_N = {3000.0, 100.0};
  record.anchorUpward_N = {2500.0, 0.0};
  EXPECT_DOUBLE_EQ(summariseAnchorLoads(record, 10000.0, 0.6, 1.0).leastHolding, 1.5);
  record.anchorUpward_N = {12000.0, 0.0};
  EXPECT_EQ(summariseAnchorLoads(record, 10000.0, 0.6, 45.0).leastHolding, 0.0);
}

// Four samples; one pulls up by more than 1 deg: a quarter of the time.
TEST(AnchorUplift, ShareOfTheSamplesThePullPointsUpBeyondTheTolerance) {
  MooringRecord record = recordOf(4);
  const double tan1 = std::tan(std::numbers::pi / 180.0);
  record.anchorHorizontal_N = {1000.0, 1000.0, 1000.0, 1000.0};
  record.anchorUpward_N = {0.0, 1000.0 * tan1 * 0.999, 1000.0 * tan1 * 1.001, -50.0};
  const AnchorLoadSummary summary = summariseAnchorLoads(record, 0.0, 0.0, 1.0);
  EXPECT_EQ(summary.upliftShare, 0.25);
  EXPECT_EQ(summary.firstUpliftTime_s, 2.0);
  const std::vector<AnchorLoadSummary> runs{summary};
  EXPECT_TRUE(checkAnchorUplift(runs, 0.25).verdict.pass);
  EXPECT_FALSE(checkAnchorUplift(runs, 0.2499).verdict.pass);
  EXPECT_EQ(checkAnchorUplift(runs, 0.2499).where.time_s, 2.0);
  const std::vector<AnchorLoadSummary> never{summariseAnchorLoads(recordOf(4), 0.0, 0.0, 1.0)};
  EXPECT_TRUE(checkAnchorUplift(never, 0.0).verdict.pass);
  EXPECT_EQ(checkAnchorUplift(never, 0.0).where.run, -1);
}

// The grounded length at the largest horizontal pull (t = 2 s: 4.2 m), not the least overall.
TEST(ChainOnSeabed, GroundedLengthAtTheLargestPull) {
  MooringRecord record = recordOf(4);
  record.anchorHorizontal_N = {1000.0, 1500.0, 3000.0, 2000.0};
  record.groundedLength_m = {10.0, 1.0, 4.2, 6.0};
  const std::vector<AnchorLoadSummary> runs{summariseAnchorLoads(record, 0.0, 0.0, 1.0)};
  EXPECT_EQ(runs[0].groundedAtMaxHorizontal_m, 4.2);
  EXPECT_TRUE(checkChainOnSeabed(runs, 4.2).verdict.pass);
  EXPECT_FALSE(checkChainOnSeabed(runs, 4.21).verdict.pass);
  EXPECT_EQ(checkChainOnSeabed(runs, 4.21).where.time_s, 2.0);
}

TEST(ReserveBuoyancy, LeastFreeboardAndTimeAwash) {
  MooringRecord record = recordOf(5);
  record.freeboard_m = {0.8, 0.3, -0.1, 0.0, 0.5};  // awash at t = 2 and 3 s: 2 of 5 samples
  const BuoySummary summary = summariseBuoy(record);
  EXPECT_EQ(summary.leastFreeboard_m, -0.1);
  EXPECT_EQ(summary.leastFreeboardTime_s, 2.0);
  EXPECT_EQ(summary.awashShare, 0.4);
  EXPECT_EQ(summary.firstAwashTime_s, 2.0);
  const std::vector<BuoySummary> runs{summary};
  const ReserveBuoyancy inside = checkReserveBuoyancy(runs, -0.1, 0.4);
  EXPECT_TRUE(inside.governing.verdict.pass);
  EXPECT_FALSE(checkReserveBuoyancy(runs, -0.099, 0.4).freeboard.verdict.pass);
  EXPECT_EQ(inside.governing.verdict.value, -0.1);  // the freeboard is the check's number
  const ReserveBuoyancy tooLong = checkReserveBuoyancy(runs, -0.1, 0.39);
  EXPECT_TRUE(tooLong.freeboard.verdict.pass);
  EXPECT_FALSE(tooLong.awash.verdict.pass);
  EXPECT_FALSE(tooLong.governing.verdict.pass);
  EXPECT_EQ(tooLong.governing.verdict.value, 0.4);  // the time awash, which alone fails
}

TEST(ReserveBuoyancy, NeverAwashPointsNowhere) {
  const std::vector<BuoySummary> runs{summariseBuoy(recordOf(3))};  // freeboard 1 m throughout
  const ReserveBuoyancy reserve = checkReserveBuoyancy(runs, 0.5, 0.0);
  EXPECT_TRUE(reserve.awash.verdict.pass);
  EXPECT_EQ(reserve.awash.where.run, -1);
  EXPECT_EQ(reserve.governing.verdict.value, 1.0);
  EXPECT_EQ(reserve.governing.where.run, 0);
}

// The buoy at (3, 4) m from an anchor at the origin at t = 1 s: 5 m.
TEST(WatchCircle, LargestDistanceFromTheAnchor) {
  MooringRecord record = recordOf(3);
  record.buoyX_m = {1.0, 3.0, 2.0};
  record.buoyY_m = {1.0, 4.0, 2.0};
  const std::vector<BuoySummary> runs{summariseBuoy(record)};
  EXPECT_TRUE(checkWatchCircle(runs, 5.0).verdict.pass);
  EXPECT_FALSE(checkWatchCircle(runs, 4.999).verdict.pass);
  EXPECT_EQ(checkWatchCircle(runs, 4.999).where.time_s, 1.0);
}

TEST(LightTilt, LargestTiltAgainstTheAllowedAngle) {
  MooringRecord record = recordOf(3);
  record.tilt_deg = {2.0, 7.5, 4.0};
  const std::vector<BuoySummary> runs{summariseBuoy(record)};
  EXPECT_TRUE(checkLightTilt(runs, 7.5).verdict.pass);
  EXPECT_FALSE(checkLightTilt(runs, 7.49).verdict.pass);
  const std::vector<BuoySummary> pointBuoy{summariseBuoy(recordOf(3))};  // no tilt recorded
  EXPECT_THROW(checkLightTilt(pointBuoy, 7.5), std::invalid_argument);
}

// Element 1 alternates 1000, 2000 N four times over 4 s: by rainflow, two cycles of range 1000 N
// (four half cycles: ASTM's rule 5 counts each range from the start as a half). Against
// N R^3 = 1000 with a breaking strength of 10 kN, R = 0.1 and N = 1e6: D = 2e-6 over 4 s.
// Standing for h hours a year: annual damage 2e-6 x 3600 h / 4, life = 4 / (7.2e-3 h) years.
// Element 0 carries a constant tension: no damage.
TEST(Fatigue, RainflowAndMinerScaledToTheHoursAYear) {
  MooringRecord record = recordOf(5, 2);
  record.elementTension_N = {{1500, 1500, 1500, 1500, 1500}, {1000, 2000, 1000, 2000, 1000}};
  const std::vector<TnCurve> curves(2, tnCurve(3.0, 1000.0));
  const std::vector<double> strength_N(2, 1.0e4);
  const RunDamage damage = runDamage(record, curves, strength_N);
  EXPECT_EQ(damage.duration_s, 4.0);
  EXPECT_EQ(damage.elementDamage[0], 0.0);
  EXPECT_NEAR(damage.elementDamage[1], 2.0e-6, 1e-18);
  // A life of exactly 60 years (3 x 20) would need h = 4 / (7.2e-3 x 60) = 9.259 h.
  const double edge_h = 4.0 / (7.2e-3 * 60.0);
  const std::vector<int> segmentOf{0, 0};
  const std::vector<FatigueRun> inside{{&damage, edge_h * (1.0 - 1e-3)}};
  const FatigueAssessment pass = checkFatigue(inside, segmentOf, 1, 20.0, 3.0);
  EXPECT_TRUE(pass.governing.verdict.pass);
  EXPECT_NEAR(pass.governing.verdict.value, 60.0 / (1.0 - 1e-3), 1e-9);
  EXPECT_EQ(pass.governing.where.element, 1);
  EXPECT_EQ(pass.governing.verdict.limit, 60.0);
  const std::vector<FatigueRun> outside{{&damage, edge_h * (1.0 + 1e-3)}};
  EXPECT_FALSE(checkFatigue(outside, segmentOf, 1, 20.0, 3.0).governing.verdict.pass);
}

// Two seeds of one condition each stand for half its hours: the same life as one seed for all
// of them; a design storm (0 hours) adds nothing; the run adding the most is named.
TEST(Fatigue, SeedsShareTheirConditionsHoursAndStormsAddNothing) {
  MooringRecord record = recordOf(5, 1);
  record.elementTension_N = {{1000, 2000, 1000, 2000, 1000}};
  const std::vector<TnCurve> curves{tnCurve(3.0, 1000.0)};
  const std::vector<double> strength_N{1.0e4};
  const RunDamage damage = runDamage(record, curves, strength_N);
  MooringRecord storm = record;
  storm.elementTension_N = {{1000, 9000, 1000, 9000, 1000}};
  const RunDamage stormDamage = runDamage(storm, curves, strength_N);
  MooringRecord milder = record;
  milder.elementTension_N = {{1000, 1500, 1000, 1500, 1000}};
  const RunDamage milderDamage = runDamage(milder, curves, strength_N);
  const std::vector<int> segmentOf{0};
  const std::vector<FatigueRun> one{{&damage, 10.0}};
  const std::vector<FatigueRun> seeds{{&milderDamage, 5.0}, {&damage, 5.0}, {&damage, 5.0}, {&stormDamage, 0.0}};
  const double oneLife = checkFatigue(one, segmentOf, 1, 20.0, 3.0).governing.verdict.value;
  // 2e-6 x 3600 x 10 / 4 = 0.018 a year: 55.6 years.
  EXPECT_NEAR(oneLife, 1.0 / 0.018, 1e-9);
  const FatigueAssessment shared = checkFatigue(seeds, segmentOf, 1, 20.0, 3.0);
  // The milder run: range 500 N, D = 2 x (0.05)^3 / 1000 = 2.5e-7, 2.5e-7 x 3600 x 5 / 4 a year.
  const double milderAnnual = 2.5e-7 * 3600.0 * 5.0 / 4.0;
  EXPECT_NEAR(shared.segments[0].annualDamage, 0.018 + milderAnnual, 1e-12);
  EXPECT_EQ(shared.governing.where.run, 1);  // the first of the two that add the most
}

}  // namespace
}  // namespace buoysim
