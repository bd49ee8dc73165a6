// An equilibrium the line cannot carry is no answer: past its breaking strength, or past the
// strain where the synthetic tension law (eq. 9) ends. Sound equilibria, and linear
// elements at any load, are not problems.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/model/model.hpp"
#include "core/statics/statics.hpp"
#include "core/statics/statics_validity.hpp"
#include "core/line/tension_law.hpp"
#include "test_models.hpp"

namespace buoysim {
namespace {

using testing::paperModelDef;
using Kind = StaticsValidityProblem::Kind;

std::optional<StaticsValidityProblem> checkSolved(const Model& model) {
  const StaticsResult statics = solveStatics(model);
  EXPECT_TRUE(statics.converged);
  return checkStaticsValidity(model, statics.frame.elementTension_N, statics.frame.elementStrain);
}

// Up to the paper's strongest current (3 m/s, T = 0.27 B_s at strain 0.12) and beyond.
TEST(StaticsValidity, PaperSystemIsSoundUpToSixMetresPerSecond) {
  for (const double current_m_s : {0.0, 0.3, 1.0, 3.0, 6.0})
    EXPECT_FALSE(checkSolved(Model(paperModelDef(current_m_s, 0.0))).has_value()) << current_m_s << " m/s";
}

// The case: the solver converges with the buoy 1418 m away on an 80 m rope.
TEST(StaticsValidity, FiftyMetresPerSecondIsPastTheBreakingStrength) {
  const auto problem = checkSolved(Model(paperModelDef(50.0, 0.0)));
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->kind, Kind::PastBreakingStrength);
  EXPECT_EQ(problem->element, 39) << "the anchor's element carries the most";
  EXPECT_NEAR(problem->tension_N / problem->breakingStrength_N, 81.3, 0.1);
  EXPECT_EQ(problem->breakingStrength_N, 1.0e5);
  EXPECT_EQ(problem->message,
            "statics: element 39 (nodes 39-40) would carry 8.13e+06 N = 81.3 x its breaking strength B_s = 1e+05 N "
            "in the current of 50 m/s; no equilibrium within the rope's strength");
}

// Four elements with tensions and strains set by hand.
class HandMadeStatics : public ::testing::Test {
 protected:
  HandMadeStatics() : model_([] {
      ModelDef def = paperModelDef(0.3, 0.0);
      def.line.elements = 4;
      def.line.clumps.clear();
      return def;
    }()) {}
  const double bs_N = 1.0e5;
  Model model_;
  std::vector<double> tension_N = {0.2e5, 0.3e5, 0.4e5, 0.5e5};
  std::vector<double> strain = {0.05, 0.08, 0.10, 0.12};
};

TEST_F(HandMadeStatics, WithinStrengthAndLawIsNoProblem) {
  tension_N[3] = bs_N;  // at B_s exactly: not past it
  strain[3] = synthetic::kFitLimitStrain;
  EXPECT_FALSE(checkStaticsValidity(model_, tension_N, strain).has_value());
}

TEST_F(HandMadeStatics, StrainPastTheLawIsAProblemBelowTheBreakingStrength) {
  strain[1] = 0.31;
  tension_N[1] = 0.98 * bs_N;  // T_v(0.30) = 0.976 B_s: the law ends just short of B_s
  strain[2] = 0.35;
  const auto problem = checkStaticsValidity(model_, tension_N, strain);
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->kind, Kind::PastStrainLimit);
  EXPECT_EQ(problem->element, 2) << "the element stretched furthest";
  EXPECT_EQ(problem->strainLimit, synthetic::kFitLimitStrain);
  EXPECT_EQ(problem->message,
            "statics: element 2 (nodes 2-3) would stretch to strain 0.35, past 0.3 where its tension law (eq. 9) ends, "
            "carrying 4e+04 N = 0.4 x its breaking strength B_s = 1e+05 N in the current of 0.3 m/s; no equilibrium "
            "within the rope's tension law");
}

TEST_F(HandMadeStatics, TheMostOverloadedElementIsReportedBeforeAnyStrain) {
  strain[0] = 0.5;
  tension_N[1] = 1.5 * bs_N;
  tension_N[2] = 2.5 * bs_N;
  const auto problem = checkStaticsValidity(model_, tension_N, strain);
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->kind, Kind::PastBreakingStrength);
  EXPECT_EQ(problem->element, 2);
  EXPECT_EQ(problem->tension_N, 2.5 * bs_N);
}

TEST_F(HandMadeStatics, MismatchedSpansAreAProgrammingError) {
  strain.pop_back();
  EXPECT_THROW(checkStaticsValidity(model_, tension_N, strain), std::invalid_argument);
}

// Eq. 3 holds at any strain and a scene gives no B_s to chain or wire: nothing to check.
TEST(StaticsValidity, LinearElementsAreNeverAProblem) {
  const Model model(testing::wireModelDef(4));
  const std::vector<double> tension_N(4, 1.0e9), strain(4, 5.0);
  EXPECT_FALSE(checkStaticsValidity(model, tension_N, strain).has_value());
}

}  // namespace
}  // namespace buoysim
