// T-N curves, Miner's damage and fatigue life against sums done by hand (the expected numbers
// are written out, not computed by the code under test), and the refusals of values the
// formulas cannot take, each naming its quantity.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "analysis/fatigue_damage.hpp"
#include "analysis/fatigue_input_error.hpp"
#include "analysis/rainflow.hpp"
#include "analysis/tn_curve.hpp"

namespace buoysim {
namespace {

TEST(TnCurve, StandardCurvesHoldApiRp2skValues) {
  const TnCurve studlink = standardTnCurve(StandardTnCurve::StudlinkChain);
  const TnCurve studless = standardTnCurve(StandardTnCurve::StudlessChain);
  const TnCurve link = standardTnCurve(StandardTnCurve::BaldtKenterLink);
  EXPECT_EQ(studlink.slope_M, 3.0);
  EXPECT_EQ(studlink.constantK(0.3), 1000.0);  // chain: K does not depend on the mean load
  EXPECT_EQ(studless.constantK(0.0), 316.0);
  EXPECT_EQ(link.constantK(0.1), 178.0);
  // Studless chain at 10 % of the breaking strength: N = 316 / 0.1^3 = 316 000 cycles.
  EXPECT_NEAR(studless.cyclesToFailure(0.1, 0.2), 316000.0, 1e-6);

  // Six-strand rope at L_m = 0.2: K = 10^(3.20 - 2.79 * 0.2) = 10^2.642 = 438.5307;
  // N at R = 0.05: 438.5307 / 0.05^4.09 = 9.187824e7.
  const TnCurve sixStrand = standardTnCurve(StandardTnCurve::SixStrandRope);
  EXPECT_EQ(sixStrand.slope_M, 4.09);
  EXPECT_NEAR(sixStrand.constantK(0.2), 438.530697775, 1e-8);
  EXPECT_NEAR(sixStrand.cyclesToFailure(0.05, 0.2) / 9.187824315551e7, 1.0, 1e-11);
  // Spiral strand at L_m = 0.1: K = 10^(3.25 - 0.343) = 807.2350; N at R = 0.08: 2.795089e8.
  const TnCurve spiral = standardTnCurve(StandardTnCurve::SpiralStrandRope);
  EXPECT_EQ(spiral.slope_M, 5.05);
  EXPECT_NEAR(spiral.constantK(0.1), 807.235030249, 1e-8);
  EXPECT_NEAR(spiral.cyclesToFailure(0.08, 0.1) / 2.795088514945574e8, 1.0, 1e-11);
  EXPECT_EQ(studless.cyclesToFailure(0.0, 0.1), std::numeric_limits<double>::infinity());
}

TEST(TnCurve, StandardCurvesAreFoundByTheirKeys) {
  ASSERT_EQ(standardTnCurveKeys().size(), 5u);
  for (std::string_view key : standardTnCurveKeys()) {
    const std::optional<StandardTnCurve> curve = findStandardTnCurve(key);
    ASSERT_TRUE(curve.has_value()) << key;
    EXPECT_EQ(standardTnCurveKey(*curve), key);
  }
  EXPECT_EQ(findStandardTnCurve("studless_chain"), StandardTnCurve::StudlessChain);
  EXPECT_FALSE(findStandardTnCurve("studles_chain").has_value());
  EXPECT_EQ(standardTnCurve(StandardTnCurve::StudlessChain).name, "API RP 2SK common studless chain");
}

template <typename Call>
void expectRefused(Call call, const std::string& quantity, const std::string& words) {
  try {
    call();
    FAIL() << "accepted a bad " << quantity;
  } catch (const FatigueInputError& error) {
    EXPECT_EQ(error.quantity(), quantity);
    EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
  }
}

TEST(TnCurve, ACurveWithoutAPositiveSlopeOrConstantIsRefused) {
  const TnCurve good = tnCurve(3.0, 1000.0, "top chain");
  EXPECT_EQ(good.constantK(0.0), 1000.0);
  expectRefused([] { tnCurve(0.0, 1000.0, "top chain"); }, "M", "'top chain': the slope M must be positive, not 0");
  expectRefused([] { tnCurve(-3.0, 1000.0); }, "M", "the slope M must be positive, not -3");
  expectRefused([] { tnCurve(std::nan(""), 1000.0); }, "M", "the slope M must be positive");
  expectRefused([] { tnCurve(3.0, 0.0); }, "K", "the constant K must be positive, not 0");
  expectRefused([] { tnCurve(3.0, -5.0); }, "K", "the constant K must be positive, not -5");
  expectRefused([] { tnCurve(3.0, INFINITY); }, "K", "the constant K must be positive");
  // A curve put together field by field is checked where it is used.
  TnCurve assembled = good;
  assembled.slope_M = -1.0;
  const std::vector<RainflowCycle> cycles{{100.0, 500.0, 1.0}};
  expectRefused([&] { minerDamage(cycles, assembled, 1000.0, 500.0); }, "M", "the slope M must be positive");
  expectRefused([&] { good.cyclesToFailure(0.1, -0.2); }, "mean_load_ratio", "at least 0, not -0.2");
  expectRefused([&] { good.cyclesToFailure(-0.1, 0.2); }, "range_ratio", "at least 0, not -0.1");
}

TEST(MinerDamage, SumOfCountsOverCyclesToFailure) {
  // Studlink chain (M 3, K 1000), breaking strength 1000 kN: a full cycle of 100 kN
  // (R = 0.1, N = 1e6) and a half cycle of 50 kN (R = 0.05, N = 8e6):
  // D = 1 / 1e6 + 0.5 / 8e6 = 1.0625e-6.
  const std::vector<RainflowCycle> cycles{{100e3, 400e3, 1.0}, {50e3, 380e3, 0.5}, {0.0, 390e3, 1.0}};
  EXPECT_NEAR(minerDamage(cycles, standardTnCurve(StandardTnCurve::StudlinkChain), 1000e3, 390e3) / 1.0625e-6, 1.0,
              1e-12);
  // Wire rope: the record's mean tension sets K. Six-strand, 2000 kN, mean 400 kN (L_m = 0.2):
  // one cycle of R = 0.05 is 1 / 9.187824e7 of its life.
  const std::vector<RainflowCycle> one{{100e3, 400e3, 1.0}};
  EXPECT_NEAR(minerDamage(one, standardTnCurve(StandardTnCurve::SixStrandRope), 2000e3, 400e3) * 9.187824315551e7, 1.0,
              1e-11);
  EXPECT_EQ(minerDamage({}, standardTnCurve(StandardTnCurve::StudlinkChain), 1000e3, 0.0), 0.0);
}

TEST(MinerDamage, RefusesABreakingStrengthOrMeanItCannotUse) {
  const TnCurve chain = standardTnCurve(StandardTnCurve::StudlessChain);
  const std::vector<RainflowCycle> cycles{{100.0, 500.0, 1.0}};
  expectRefused([&] { minerDamage(cycles, chain, 0.0, 500.0); }, "breaking_strength_N",
                "the breaking strength (N) must be positive, not 0");
  expectRefused([&] { minerDamage(cycles, chain, -1e5, 500.0); }, "breaking_strength_N", "not -100000");
  expectRefused([&] { minerDamage(cycles, chain, 1e5, -1.0); }, "mean_tension_N", "at least 0, not -1");
  expectRefused([&] { tensionHistoryDamage({}, chain, 1e5); }, "sample", "holds no samples");
}

TEST(MinerDamage, ASinusoidalTensionRecordByHand) {
  // 20 kN +- 5 kN over 50 periods of 8 s, trough to trough (400 s): 50 cycles of 10 kN.
  // Studless chain on 200 kN: R = 0.05, N = 316 / 0.05^3 = 2.528e6, D = 50 / 2.528e6.
  std::vector<double> tension_N;
  for (int i = 0; i <= 50 * 80; ++i) tension_N.push_back(20e3 - 5e3 * std::cos(2.0 * std::numbers::pi * i / 80.0));
  const HistoryDamage record = tensionHistoryDamage(tension_N, standardTnCurve(StandardTnCurve::StudlessChain), 200e3);
  EXPECT_NEAR(record.damage / (50.0 / 2.528e6), 1.0, 1e-9);
  EXPECT_NEAR(record.cycleCount, 50.0, 1e-12);
  EXPECT_NEAR(record.largestRange_N, 10e3, 1e-6);
  EXPECT_NEAR(record.meanTension_N, 20e3, 20e3 * 2.0 / static_cast<double>(tension_N.size()));

  // That record stands for a sea state of probability 0.1: 876.6 h a year.
  // D_year = D * 3600 * 876.6 / 400 = D * 7889.4; life = 1 / D_year.
  const ConditionDamage condition{record.damage, 400.0, hoursPerYearOf(0.1)};
  EXPECT_DOUBLE_EQ(hoursPerYearOf(0.1), 876.6);
  EXPECT_NEAR(annualDamage(condition) / (50.0 / 2.528e6 * 7889.4), 1.0, 1e-9);
}

TEST(FatigueLife, AnnualDamageSumsTheConditionsAndLifeIsItsInverse) {
  // Three conditions: 1e-5 over 1800 s for 4383 h (p = 0.5), 4e-5 over 3600 s for 2629.8 h
  // (p = 0.3), 0 over 600 s for 1753.2 h. D_year = 1e-5 * 8766 + 4e-5 * 2629.8 + 0
  // = 0.08766 + 0.105192 = 0.192852 a year: a life of 5.1853 years.
  const std::vector<ConditionDamage> conditions{
      {1e-5, 1800.0, 4383.0}, {4e-5, 3600.0, 2629.8}, {0.0, 600.0, 1753.2}};
  const FatigueLife life = fatigueLife(conditions);
  EXPECT_NEAR(life.annualDamage, 0.192852, 1e-12);
  EXPECT_NEAR(life.life_years, 1.0 / 0.192852, 1e-9);
  const FatigueLife none = fatigueLife(std::vector<ConditionDamage>{{0.0, 600.0, 8766.0}});
  EXPECT_EQ(none.annualDamage, 0.0);
  EXPECT_EQ(none.life_years, std::numeric_limits<double>::infinity());
}

TEST(FatigueLife, RefusesDurationsHoursAndProbabilitiesItCannotUse) {
  expectRefused([] { annualDamage({1e-5, 0.0, 100.0}); }, "duration_s", "the simulated duration (s) must be positive");
  expectRefused([] { annualDamage({1e-5, 600.0, -1.0}); }, "hours_per_year", "at least 0, not -1");
  expectRefused([] { annualDamage({1e-5, 600.0, 9000.0}); }, "hours_per_year", "9000 hours a year is more than");
  expectRefused([] { annualDamage({-1e-5, 600.0, 10.0}); }, "damage", "at least 0");
  expectRefused([] { hoursPerYearOf(1.5); }, "probability", "must lie in [0, 1], not 1.5");
  expectRefused([] { hoursPerYearOf(-0.1); }, "probability", "not -0.1");
}

}  // namespace
}  // namespace buoysim
