// Static equilibrium: convergence on the paper's system, and analytic limits.
#include <gtest/gtest.h>

#include <cmath>

#include "core/model/model.hpp"
#include "core/statics/statics.hpp"
#include "analysis/statistics.hpp"
#include "test_models.hpp"

namespace buoysim {
namespace {

using testing::paperModelDef;

class PaperStatics : public ::testing::TestWithParam<double> {};

TEST_P(PaperStatics, ConvergesBelowTolerance) {
  const Model model(paperModelDef(GetParam()));
  const StaticsResult statics = solveStatics(model);
  EXPECT_TRUE(statics.converged) << "residual " << statics.residual_N << " N";
  EXPECT_LE(statics.residual_N, statics.tolerance_N);
  EXPECT_EQ(statics.tolerance_N, StaticsSettings{}.forceTolerance_N);  // the paper's system: the absolute floor
  EXPECT_GT(statics.frame.buoyDraft_m, 0.0);
  EXPECT_LT(statics.frame.buoyDraft_m, model.buoy.height_m);
  for (double tension : statics.frame.elementTension_N) EXPECT_GE(tension, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Currents, PaperStatics, ::testing::Values(0.0, 0.15, 0.30, 1.0, 3.0));

// A large buoy on heavy chain in a strong current carries ~1e6 N: its tolerance is relative
// to the forces balanced, and at that tolerance the buoy's vertical balance (eq. 25) holds
// to the same relative precision.
TEST(Statics, HeavySystemConvergesToARelativeTolerance) {
  ModelDef def = paperModelDef(2.0, 0.0);
  def.water.depth_m = 100.0;
  def.buoy.diameter_m = 8.0;
  def.buoy.height_m = 10.0;
  def.buoy.mass_kg = 1.2e5;
  SegmentDef chain;
  chain.law = TensionLaw::Linear;
  chain.chain = true;
  chain.length_m = 160.0;
  chain.diameter_m = 0.15;
  chain.mass_per_length_kg_m = 250.0;
  chain.specific_gravity = 7.8;
  chain.axial_stiffness_N = 5.0e8;
  chain.drag_normal = 0.0;  // the current loads the buoy alone: the balance below is exact
  def.line.segments = {chain};
  def.line.clumps.clear();
  const Model model(def);
  const StaticsResult statics = solveStatics(model);
  ASSERT_TRUE(statics.converged) << "residual " << statics.residual_N << " N, tolerance " << statics.tolerance_N;
  const StaticsSettings settings;
  EXPECT_GT(statics.tolerance_N, settings.forceTolerance_N);
  EXPECT_DOUBLE_EQ(statics.tolerance_N, settings.relativeForceTolerance * staticForceScale_N(model));
  EXPECT_GT(statics.frame.topTension_N(), 1.0e5);
  // Buoyancy of the draft = buoy weight + half the top element's net weight (lumped on the
  // buoy's node) + the top element's vertical pull.
  const double dx = statics.frame.nodeX_m[1] - statics.frame.nodeX_m[0];
  const double dz = statics.frame.nodeZ_m[1] - statics.frame.nodeZ_m[0];
  const double pullDown_N = statics.frame.topTension_N() * dz / std::hypot(dx, dz);
  const double buoyancy_N = model.buoy.buoyancyCoeff_N_m * statics.frame.buoyDraft_m;
  const double weight_N = def.buoy.mass_kg * def.water.gravity_m_s2;
  EXPECT_NEAR(buoyancy_N, weight_N + 0.5 * model.netWeight_N[0] + pullDown_N, 1e-9 * buoyancy_N);
}

TEST(PaperStatics, TopTensionsMatchTheProjectsReferenceValues) {
  // MODEL.md: with the chosen parameters the static top tension is about 102, 121, 172,
  // 431, 930, 1800 and 6000 lbf at 0.15 ... 3 m/s. Rounded values: allow 3 %.
  const std::pair<double, double> expected[] = {{0.15, 102}, {0.30, 121}, {0.5, 172}, {1.0, 431},
                                                {1.5, 930},  {2.0, 1800}, {3.0, 6000}};
  for (const auto& [current_m_s, tension_lbf] : expected) {
    const Model model(paperModelDef(current_m_s));
    const StaticsResult statics = solveStatics(model);
    ASSERT_TRUE(statics.converged);
    EXPECT_NEAR(toPoundsForce(statics.frame.topTension_N()), tension_lbf, 0.03 * tension_lbf)
        << "at U = " << current_m_s << " m/s";
  }
}

TEST(PaperStatics, StillWaterFoldsTheBuoyantRopeBackOverTheClump) {
  const Model model(paperModelDef(0.0));
  const StaticsResult statics = solveStatics(model);
  ASSERT_TRUE(statics.converged);
  // Nothing pushes sideways: the line hangs vertically under the buoy ...
  for (double x : statics.frame.nodeX_m) EXPECT_NEAR(x, 0.0, 1e-3);
  // ... and the floating rope below the clump rises above it before turning down.
  const int clumpNode = 11;  // 22 m below the buoy, 2 m elements
  ASSERT_NE(model.clumpNetWeight_N[clumpNode], 0.0);
  double shallowestBelowClump = 1e9;
  for (int i = clumpNode + 1; i < model.elementCount(); ++i)
    shallowestBelowClump = std::min(shallowestBelowClump, statics.frame.nodeZ_m[i]);
  EXPECT_LT(shallowestBelowClump, statics.frame.nodeZ_m[clumpNode] - 5.0);
}

TEST(PaperStatics, StrainMemoryStartsAtTheStaticStrain) {
  const Model model(paperModelDef(1.0));
  const StaticsResult statics = solveStatics(model);
  for (int e = 0; e < model.elementCount(); ++e)
    EXPECT_DOUBLE_EQ(statics.state.maxStrain[e], std::max(0.0, statics.frame.elementStrain[e]));
}

TEST(TautVerticalLine, TensionIsTheBuoysNetBuoyancy) {
  // A neutrally buoyant wire shorter than the depth, in still water: it pulls the buoy down
  // until B_Z s - m_b g = T = EA (stretch) / L0, with h - s = L0 + stretch.
  ModelDef def = testing::wireModelDef(20);
  SegmentDef& wire = def.line.segments[0];
  wire.length_m = 49.0;
  wire.specific_gravity = 1.0;
  const Model model(def);
  const StaticsResult statics = solveStatics(model);
  ASSERT_TRUE(statics.converged);
  const double g = def.water.gravity_m_s2, h = def.water.depth_m, L0 = wire.length_m, EA = wire.axial_stiffness_N;
  const double BZ = model.buoy.buoyancyCoeff_N_m, mg = def.buoy.mass_kg * g;
  const double draft = (h - L0 + L0 * mg / EA) / (1.0 + L0 * BZ / EA);
  const double tension = BZ * draft - mg;
  EXPECT_NEAR(statics.frame.buoyDraft_m, draft, 1e-9);
  for (double t : statics.frame.elementTension_N) EXPECT_NEAR(t, tension, 1e-6 * tension);
  EXPECT_NEAR(statics.frame.nodeX_m.front(), 0.0, 1e-9);
}

}  // namespace
}  // namespace buoysim
