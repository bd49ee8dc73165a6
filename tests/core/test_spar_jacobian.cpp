// A spar's Jacobian (spar_jacobian.hpp: its rows with the line's pull by the line's analytic
// Jacobian, the body's own stage by differences with the sea at the hull held; the line's rows
// analytic) against forward differences of the whole right-hand side (difference_jacobian.hpp),
// on a spar tilted and turned out of its equilibrium, rolling, pitching, yawing and moving, on a
// chain whose nodes move too, in a current and a wind across it. Without waves the two must
// agree to the differences' own accuracy: nothing is left out. In waves the Jacobian leaves out
// how the water's motion and the waterline's elevation change as the body moves through them
// (spar_jacobian.hpp), which the differences of the whole right-hand side include: the test
// bounds that part by the waves' steepness.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/line/dynamics.hpp"
#include "core/model/state.hpp"
#include "core/solver/kinematic_matrix.hpp"
#include "core/statics/statics.hpp"
#include "dynamics_differences.hpp"

namespace buoysim {
namespace {

// scenes/spar.yaml's hull (a tail tube, a float and a tower; the superstructure's windage) on
// 30 m of chain in 20 m, its padeye 0.5 m above the keel.
ModelDef sparInWindAndCurrent(double waveHeight_m) {
  ModelDef def;
  def.water.depth_m = 20.0;
  def.waves.type = waveHeight_m > 0.0 ? WaveType::Airy : WaveType::None;
  def.waves.height_m = waveHeight_m;
  def.waves.period_s = 6.0;
  def.waves.ramp_s = 0.0;
  def.waves.direction_deg = 25.0;
  def.current.speed_m_s = 0.6;
  def.current.direction_deg = -20.0;
  def.wind.speed_m_s = 14.0;
  def.wind.direction_deg = 70.0;
  def.wind.profile = WindProfileType::Power;
  def.buoy.model = BuoyModelType::Spar;
  def.buoy.mass_kg = 1000.0;
  CylinderDef tail, body, tower;
  tail.length_m = 4.0;
  tail.diameter_m = 0.35;
  body.length_m = 1.6;
  body.diameter_m = 1.2;
  tower.length_m = 3.4;
  tower.diameter_m = 0.3;
  def.buoy.cylinders = {tail, body, tower};
  def.buoy.centre_of_mass_m = 1.8;
  def.buoy.radius_of_gyration_m = 2.2;
  def.buoy.yaw_radius_of_gyration_m = 0.3;
  def.buoy.padeye_m = 0.5;
  def.buoy.superstructure.area_m2 = 0.8;
  def.buoy.superstructure.drag = 1.2;
  def.buoy.superstructure.centre_m = 8.0;
  SegmentDef chain;
  chain.law = TensionLaw::Linear;
  chain.chain = true;
  chain.length_m = 30.0;
  chain.diameter_m = 0.0302;
  chain.mass_per_length_kg_m = 5.6;
  chain.specific_gravity = 7.66;
  chain.axial_stiffness_N = 2.19e7;
  chain.damping_Ns = 2215.0;
  chain.drag_model = DragModel::Morison;
  chain.drag_normal = 1.333;
  chain.drag_axial = 0.639;
  chain.added_mass_normal = 1.0;
  chain.added_mass_axial = 0.5;
  def.line.segments = {chain};
  def.line.elements = 12;
  def.seabed.friction = 0.0;
  return def;
}

// The equilibrium in the current alone (no wind, along +X), then the body tilted 12 deg and
// turned, with rates, and every node moving: the state under test.
std::vector<double> movingState(const Model& model, std::vector<double>& maxStrain) {
  ModelDef calm = model.def;
  calm.wind.speed_m_s = 0.0;
  calm.current.direction_deg = 0.0;
  calm.waves.type = WaveType::None;
  const StaticsResult statics = solveStatics(Model(calm));
  EXPECT_TRUE(statics.converged) << statics.residual_N;
  std::vector<double> y = statics.state.y;
  maxStrain = statics.state.maxStrain;
  using H = SparStateLayout;
  y[H::kRoll] = 0.12;
  y[H::kPitch] = -0.17;
  y[H::kYaw] = 0.4;
  y[H::kRates + H::kRoll] = 0.05;
  y[H::kRates + H::kPitch] = -0.08;
  y[H::kRates + H::kYaw] = 0.03;
  const std::span<double> line = lineState(model, std::span<double>(y));
  for (int i = 0; i < model.freeNodeCount(); ++i)
    StateLayout::setVelocity(line, i, Vec3(0.3 * std::sin(0.7 * i + 0.3), 0.2 * std::cos(1.3 * i),
                                           0.25 * std::sin(0.4 * i + 1.1)));
  return y;
}

struct Comparison {
  double worstPosition = 0.0, worstVelocity = 0.0;  // |analytic - differences| / the block's scale
  int worstPositionRow = -1, worstVelocityRow = -1;
};

// How an entry's difference is scaled: by the largest entry of its 3x3 block in the differences
// (a block of the position or of the velocity columns of one node or of the head), so that a
// spar's own terms (the waterplane's stiffness, the drag) are not judged against the chain's far
// larger stiffness in the same row (a block of near-zero entries against 1e-6 of its row's
// largest instead); or by its row's largest, as the Newton matrix I - gamma J weighs it.
enum class Scale { Block, Row };

Comparison compare(const Model& model, const std::vector<double>& y, const std::vector<double>& maxStrain, int firstRow,
                   int lastRow, Scale scaling) {
  Dynamics dynamics(model, model.ocean);
  const double t_s = 13.0;
  const int blocks = model.stateSize() / 6;
  KinematicMatrix analytic(blocks, 3, true), difference(blocks, 3, true);
  analytic.qv = 1.0;
  dynamics.jacobian(t_s, y, maxStrain, analytic);
  EXPECT_TRUE(testing::differencesOfDynamics(dynamics, t_s, y, maxStrain, difference));
  Comparison result;
  const int size = model.stateSize();
  for (int row = firstRow; row < lastRow; ++row) {
    if (row % 6 < 3) continue;  // q rows: exact in both
    const int firstInBlock = row - row % 3;
    double rowScale = 0.0;
    for (int column = 0; column < size; ++column) rowScale = std::max(rowScale, std::abs(difference.element(row, column)));
    for (int column = 0; column < size; ++column) {
      const int blockColumn = column - column % 3;
      double blockScale = 0.0;
      for (int r = firstInBlock; r < firstInBlock + 3; ++r)
        for (int c = blockColumn; c < blockColumn + 3; ++c)
          blockScale = std::max(blockScale, std::abs(difference.element(r, c)));
      const double scale = scaling == Scale::Row ? rowScale : std::max(blockScale, 1e-6 * rowScale);
      const double error = std::abs(analytic.element(row, column) - difference.element(row, column)) / (scale + 1e-12);
      const bool positionColumn = column % 6 < 3;
      double& worst = positionColumn ? result.worstPosition : result.worstVelocity;
      int& worstRow = positionColumn ? result.worstPositionRow : result.worstVelocityRow;
      if (error > worst) {
        worst = error;
        worstRow = row;
      }
    }
  }
  return result;
}

// Rows 0-11: the head block's and the padeye's (the spar's own); the rest the line's.
constexpr int kSparRows = 12;

TEST(SparJacobian, MatchesDifferencesOfTheWholeRightHandSideInWindAndCurrent) {
  const Model model(sparInWindAndCurrent(0.0));
  ASSERT_TRUE(model.hasSpar);
  std::vector<double> maxStrain;
  const std::vector<double> y = movingState(model, maxStrain);
  // The differences' own accuracy as in test_jacobian.cpp: ~1e-7 of the scale in the position
  // columns, round-off of ~1e-4 of it in the velocity columns (here ~5e-6).
  const Comparison spar = compare(model, y, maxStrain, 0, kSparRows, Scale::Block);
  EXPECT_LT(spar.worstPosition, 1e-5) << "row " << spar.worstPositionRow;
  EXPECT_LT(spar.worstVelocity, 1e-3) << "row " << spar.worstVelocityRow;
  EXPECT_GT(spar.worstPosition, 0.0);  // computed independently
  const Comparison line = compare(model, y, maxStrain, kSparRows, model.stateSize(), Scale::Block);
  EXPECT_LT(line.worstPosition, 1e-5) << "row " << line.worstPositionRow;
  EXPECT_LT(line.worstVelocity, 1e-3) << "row " << line.worstVelocityRow;
}

TEST(SparJacobian, LeavesOutOnlyTheWavesGradientsInWaves) {
  const double height_m = 1.5;
  const Model model(sparInWindAndCurrent(height_m));
  std::vector<double> maxStrain;
  const std::vector<double> y = movingState(model, maxStrain);
  // What the held sea leaves out — the surface's slope under the waterline times the waterplane's
  // stiffness, the kinematics' gradients times the drag's and inertia's own terms — is of the
  // order of the waves' steepness k H / 2 (0.084 for these 1.5 m, 6 s waves in 20 m) times those
  // terms, which the chain's stiffness in the same rows dwarfs: in the Newton matrix, against
  // each row's largest entry, it stays below a tenth of the steepness (the velocity columns,
  // where nothing is left out, as without waves). Against the blocks' own scales it is not small
  // (the heave's small dependence on the pitch, say, beside the surface's slope).
  const double steepness = 0.5 * model.ocean.waveNumber_rad_m() * height_m;
  const Comparison spar = compare(model, y, maxStrain, 0, kSparRows, Scale::Row);
  EXPECT_LT(spar.worstPosition, 0.1 * steepness) << "row " << spar.worstPositionRow;
  EXPECT_GT(spar.worstPosition, 1e-5) << "the waves' gradients should show";
  const Comparison velocity = compare(model, y, maxStrain, 0, kSparRows, Scale::Block);
  EXPECT_LT(velocity.worstVelocity, 1e-3) << "row " << velocity.worstVelocityRow;
}

}  // namespace
}  // namespace buoysim
