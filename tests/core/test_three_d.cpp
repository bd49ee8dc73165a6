// The 3-D core against independent truths: the 2-D results recorded before the change,
// rotational invariance about the vertical, crossing waves and current, the rotated
// catenary, a twisted line's balance, and seabed friction's law.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "analysis/watch_circle.hpp"
#include "core/line/dynamics.hpp"
#include "core/simulation.hpp"
#include "core/model/state.hpp"
#include "core/statics/statics.hpp"
#include "analysis/statistics.hpp"
#include "scene/scene_loader.hpp"
#include "test_models.hpp"

namespace buoysim {
namespace {

constexpr double kDegree_rad = std::numbers::pi / 180.0;

// A whole run of a scene: top-tension statistics over the analysis window, the buoy's
// track and the largest |Y| of any node or buoy velocity at any sample.
struct RunRecord {
  RunningStatistics topTension;
  std::vector<double> time_s, buoyX_m, buoyY_m, topTension_N;
  double largestY = 0.0;
  RunStatus status = RunStatus::Failed;
};

RunRecord runScene(const SceneDef& scene) {
  const Model model(scene.model);
  const StaticsResult statics = solveStatics(model);
  EXPECT_TRUE(statics.converged);
  RunRecord record;
  const double start_s = scene.simulation.analysis_start_s;
  const SimulationResult result =
      simulate(model, scene.simulation, statics.state, outputGrid(scene.simulation), [&](const Frame& frame) {
        for (double y : frame.nodeY_m) record.largestY = std::max(record.largestY, std::abs(y));
        record.largestY = std::max(record.largestY, std::abs(frame.nodeVelocityY_m_s.front()));
        if (frame.time_s >= start_s - 1e-9) {
          record.topTension.add(frame.topTension_N());
          record.time_s.push_back(frame.time_s);
          record.buoyX_m.push_back(frame.nodeX_m.front());
          record.buoyY_m.push_back(frame.nodeY_m.front());
          record.topTension_N.push_back(frame.topTension_N());
        }
        return true;
      });
  record.status = result.status;
  return record;
}

RunRecord runScene(const std::string& path, const std::vector<std::string>& overrides = {}) {
  return runScene(loadScene(path, overrides));
}

double relative(double value, double reference) { return std::abs(value - reference) / std::abs(reference); }

// --- 2-D identity ------------------------------------------------------------------------

// Top-tension statistics of the Table 1 scenes over 100-600 s (N) at the scenes' default BDF2
// tolerance. First recorded with the 2-D core (X, Z state) before the 3-D change, which the
// 3-D core with the difference-quotient Jacobian reproduced to round-off. Re-recorded with
// the analytic Jacobian, whose different Newton iterates move the statistics at the
// integrator's tolerance (up to 8e-5 in the minimum): both sets converge to the same values
// as the tolerance tightens (rtol 7e-6, 7e-7, 7e-8; the commit that re-recorded them gives
// the numbers), so the new values are the 2-D results as much as the old ones were.
struct Recorded2d {
  const char* scene;
  double mean_N, max_N, min_N, std_N;
};
constexpr Recorded2d kRecorded2d[] = {
    {"scenes/table1_h1_u015.yaml", 474.06552459643973, 487.35351169865953, 457.72284966622163, 9.6054632612156041},
    {"scenes/table1_h1_u030.yaml", 577.28301803749287, 701.56795888003478, 509.88607054306721, 66.192331029965672},
    {"scenes/table1_h2_u030.yaml", 681.39544904659351, 1097.6844183005326, 476.3701081366018, 209.30473941749884},
};

class TwoDimensionalIdentity : public ::testing::TestWithParam<Recorded2d> {};

// Waves and current along +X: the 3-D core must give the 2-D results (the step control
// measures horizontal vectors, so Y components that stay 0 change nothing), and Y stays
// exactly 0.
TEST_P(TwoDimensionalIdentity, TableOneScenesGiveThe2dStatisticsAndYStaysZero) {
  const Recorded2d& recorded = GetParam();
  const RunRecord run = runScene(recorded.scene);
  ASSERT_EQ(run.status, RunStatus::Completed);
  EXPECT_EQ(run.largestY, 0.0);
  constexpr double kRoundOff = 1e-12;
  EXPECT_LT(relative(run.topTension.mean(), recorded.mean_N), kRoundOff) << run.topTension.mean();
  EXPECT_LT(relative(run.topTension.max(), recorded.max_N), kRoundOff) << run.topTension.max();
  EXPECT_LT(relative(run.topTension.min(), recorded.min_N), kRoundOff) << run.topTension.min();
  EXPECT_LT(relative(run.topTension.standardDeviation(), recorded.std_N), kRoundOff)
      << run.topTension.standardDeviation();
}

INSTANTIATE_TEST_SUITE_P(TableOne, TwoDimensionalIdentity, ::testing::ValuesIn(kRecorded2d),
                         [](const auto& testInfo) {
                           std::string name = testInfo.param.scene;
                           name = name.substr(name.find('/') + 1);
                           return name.substr(0, name.find('.'));
                         });

// --- Rotational invariance -----------------------------------------------------------------

// Every direction turned by 37 deg: the same statistics, and the buoy's track turned by 37 deg.
TEST(RotationalInvariance, RotatingEveryDirectionRotatesTheRun) {
  constexpr double kTurn_deg = 37.0;
  const std::vector<std::string> shorter = {"simulation.duration_s=300", "simulation.integrator.rtol=1e-6",
                                            "simulation.integrator.atol=1e-6"};
  std::vector<std::string> turnedKeys = shorter;
  turnedKeys.insert(turnedKeys.end(), {"waves.direction_deg=37", "current.direction_deg=37"});
  const RunRecord along = runScene("scenes/paper.yaml", shorter);
  const RunRecord turned = runScene("scenes/paper.yaml", turnedKeys);
  ASSERT_EQ(along.status, RunStatus::Completed);
  ASSERT_EQ(turned.status, RunStatus::Completed);
  // The step control and the analytic Jacobian are rotation-invariant, but the arithmetic in
  // turned coordinates rounds differently: the Newton iterates differ at round-off, a step
  // then falls elsewhere, and from there on the runs (and the rope's strain memory, updated
  // at step ends) differ at the integrator's tolerance, not at round-off. At the scenes'
  // rtol 7e-6 the minimum, the most sensitive statistic, moves by ~1e-4 (its own error
  // against a 100x tighter run is ~2e-4); at rtol 1e-6, used here, the runs agree to
  // (measured) 4e-7 in the mean, 2e-6 in the maximum, 3e-6 in the minimum and the std.
  constexpr double kAgreement = 2e-5;
  EXPECT_LT(relative(turned.topTension.mean(), along.topTension.mean()), 1e-6);
  EXPECT_LT(relative(turned.topTension.max(), along.topTension.max()), kAgreement);
  EXPECT_LT(relative(turned.topTension.min(), along.topTension.min()), kAgreement);
  EXPECT_LT(relative(turned.topTension.standardDeviation(), along.topTension.standardDeviation()), kAgreement);
  ASSERT_EQ(turned.time_s.size(), along.time_s.size());
  const double c = std::cos(kTurn_deg * kDegree_rad), s = std::sin(kTurn_deg * kDegree_rad);
  double worst_m = 0.0;
  for (size_t k = 0; k < along.time_s.size(); ++k) {
    const double expectedX = c * along.buoyX_m[k] - s * along.buoyY_m[k];
    const double expectedY = s * along.buoyX_m[k] + c * along.buoyY_m[k];
    worst_m = std::max({worst_m, std::abs(turned.buoyX_m[k] - expectedX), std::abs(turned.buoyY_m[k] - expectedY)});
  }
  EXPECT_LT(worst_m, 5e-4) << "the turned track is not the track turned";  // 1e-5 of the 46 m offset
  EXPECT_GT(std::abs(turned.buoyY_m.back()), 20.0) << "the turned run did not leave the X axis";
}

// --- Crossing waves and current ------------------------------------------------------------

// Mean zero-up-crossing period of a signal about its mean.
double upCrossingPeriod_s(const std::vector<double>& time_s, const std::vector<double>& value) {
  double mean = 0.0;
  for (double v : value) mean += v / static_cast<double>(value.size());
  std::vector<double> crossings_s;
  for (size_t k = 1; k < value.size(); ++k)
    if (value[k - 1] < mean && value[k] >= mean)
      crossings_s.push_back(time_s[k - 1] + (mean - value[k - 1]) / (value[k] - value[k - 1]) * (time_s[k] - time_s[k - 1]));
  if (crossings_s.size() < 2) return 0.0;
  return (crossings_s.back() - crossings_s.front()) / static_cast<double>(crossings_s.size() - 1);
}

// Waves along X, current along Y: the buoy drifts along Y and surges along X; the tension
// oscillates at the wave period.
TEST(CrossingFlow, BuoyDriftsWithTheCurrentAndTensionFollowsTheWaves) {
  const RunRecord run = runScene("scenes/paper.yaml", {"simulation.duration_s=300", "current.direction_deg=90"});
  ASSERT_EQ(run.status, RunStatus::Completed);
  const WatchCircle circle = computeWatchCircle(run.time_s, run.buoyX_m, run.buoyY_m, 0.0, 0.0);
  // Along Y but for a small mean push along X from the waves: the buoy's draft, and so its
  // wetted side, is largest under the crests, where the orbital flow runs with the waves.
  EXPECT_NEAR(circle.meanBearing_deg, 90.0, 3.0);
  EXPECT_LT(circle.meanBearing_deg, 90.0);
  EXPECT_GT(circle.meanOffset_m, 40.0);
  double xLow = run.buoyX_m.front(), xHigh = xLow;
  for (double x : run.buoyX_m) {
    xLow = std::min(xLow, x);
    xHigh = std::max(xHigh, x);
  }
  EXPECT_GT(xHigh - xLow, 0.3) << "no surge along the waves";
  EXPECT_NEAR(upCrossingPeriod_s(run.time_s, run.topTension_N), 10.0, 0.2);
}

// --- Statics --------------------------------------------------------------------------------

Vec3 nodeOf(const Frame& frame, size_t i) { return {frame.nodeX_m[i], frame.nodeY_m[i], frame.nodeZ_m[i]}; }

// A uniform (or power-law) current towards theta: the 2-D equilibrium turned by theta.
TEST(Statics3d, CurrentOfOneDirectionGivesThe2dLineTurned) {
  for (const CurrentProfileType profile : {CurrentProfileType::Uniform, CurrentProfileType::Power}) {
    ModelDef along = testing::paperModelDef(0.5);
    along.current.profile = profile;
    ModelDef turned = along;
    turned.current.direction_deg = 130.0;
    const StaticsResult a = solveStatics(Model(along));
    const StaticsResult b = solveStatics(Model(turned));
    ASSERT_TRUE(a.converged && b.converged);
    const double c = std::cos(130.0 * kDegree_rad), s = std::sin(130.0 * kDegree_rad);
    for (size_t i = 0; i < a.frame.nodeX_m.size(); ++i) {
      const Vec3 p = nodeOf(a.frame, i), q = nodeOf(b.frame, i);
      EXPECT_EQ(p.y(), 0.0);
      EXPECT_NEAR(q.x(), c * p.x(), 1e-8) << "node " << i;
      EXPECT_NEAR(q.y(), s * p.x(), 1e-8) << "node " << i;
      EXPECT_NEAR(q.z(), p.z(), 1e-8) << "node " << i;
    }
    EXPECT_NEAR(b.frame.topTension_N(), a.frame.topTension_N(), 1e-7 * a.frame.topTension_N());
  }
}

// A current turning from 0 deg at the surface to 90 deg at the seabed: every node balances,
// and the line turns with the water: the deeper an element, the further its horizontal
// direction has turned towards 90 deg.
TEST(Statics3d, TwistedProfileBalancesAndTurnsTheLineWithDepth) {
  const SceneDef scene = loadScene("scenes/twisted.yaml");
  const Model model(scene.model);
  const StaticsResult statics = solveStatics(model);
  ASSERT_TRUE(statics.converged);
  EXPECT_LE(statics.residual_N, statics.tolerance_N);
  // The residual is the worst component of the full 3-D net force on any free node.
  Dynamics calm(model, model.ocean.withoutWaves());
  const NodeForces& forces = calm.netForces(0.0, statics.state.y, std::vector<double>(model.elementCount(), 0.0));
  for (int i = 0; i < model.freeNodeCount(); ++i)
    EXPECT_LE(forces.force_N[i].lpNorm<Eigen::Infinity>(), statics.tolerance_N) << "node " << i;
  const Frame& frame = statics.frame;
  // Bearing of each element seen from its lower end, i.e. where the flow has pushed it.
  std::vector<double> bearing_deg;
  for (int e = 0; e < model.elementCount(); ++e) {
    const Vec3 up = nodeOf(frame, e) - nodeOf(frame, e + 1);
    if (horizontalLength(up) < 0.05 * model.restLength_m[e]) continue;  // nearly vertical: no bearing
    bearing_deg.push_back(horizontalOffset(up.x(), up.y()).bearing_deg);
  }
  ASSERT_GE(bearing_deg.size(), 10u);
  EXPECT_GT(bearing_deg.back() - bearing_deg.front(), 30.0) << "the line did not turn with the current";
  for (double b : bearing_deg) {
    EXPECT_GE(b, -1.0);
    EXPECT_LE(b, 91.0);
  }
  EXPECT_GT(frame.nodeY_m.front(), 1.0) << "the buoy was not pushed towards the deep current's side";
}

// --- Seabed friction ------------------------------------------------------------------------

// A chain node resting on the seabed: the normal force K_F (Z - h), Coulomb friction
// mu N against the horizontal velocity above v_c, growing linearly with speed below it,
// and nothing vertical from friction.
TEST(SeabedFriction, OpposesSlidingWithMuTimesTheNormalForce) {
  ModelDef def = testing::wireModelDef(4);
  def.seabed.friction = 0.6;
  def.seabed.friction_velocity_m_s = 0.01;
  def.line.segments[0].drag_normal = 0.0;
  const Model model(def);
  const double depth_m = model.anchor_m.z();
  const double penetration_m = 0.002;
  const double normal_N = def.seabed.stiffness_N_m * penetration_m;
  auto frictionAt = [&](const Vec3& velocity_m_s) {
    // Node 2 on the seabed; the others placed so that every element is slack (no tension).
    std::vector<double> y(static_cast<size_t>(model.stateSize()), 0.0);
    for (int i = 0; i < model.freeNodeCount(); ++i)
      StateLayout::setPosition(y, i, {0.0, 0.0, depth_m - 0.5 * (4 - i) * model.restLength_m[0] * 0.1});
    StateLayout::setPosition(y, 2, {0.0, 0.0, depth_m + penetration_m});
    StateLayout::setVelocity(y, 2, velocity_m_s);
    Dynamics withFriction(model, model.ocean.withoutWaves());
    const Vec3 force = withFriction.netForces(0.0, y, std::vector<double>(model.elementCount(), 0.0)).force_N[2];
    def.seabed.friction = 0.0;
    const Model frictionless(def);
    def.seabed.friction = 0.6;
    Dynamics without(frictionless, frictionless.ocean.withoutWaves());
    return Vec3(force - without.netForces(0.0, y, std::vector<double>(model.elementCount(), 0.0)).force_N[2]);
  };
  const Vec3 sliding = frictionAt({0.3, -0.4, 0.1});  // 0.5 m/s horizontally
  EXPECT_NEAR(horizontalLength(sliding), 0.6 * normal_N, 1e-9 * normal_N);
  EXPECT_NEAR(sliding.x() / horizontalLength(sliding), -0.6, 1e-12);
  EXPECT_NEAR(sliding.y() / horizontalLength(sliding), 0.8, 1e-12);
  EXPECT_EQ(sliding.z(), 0.0);
  const Vec3 creeping = frictionAt({0.004, 0.0, 0.0});  // below v_c: mu N v / v_c
  EXPECT_NEAR(creeping.x(), -0.6 * normal_N * 0.4, 1e-9 * normal_N);
  EXPECT_EQ(horizontalLength(frictionAt(Vec3::Zero())), 0.0) << "friction at rest";
}

}  // namespace
}  // namespace buoysim

namespace buoysim {
namespace {

// A chain lying on the seabed, held by a buoy in a current along +X, then pushed sideways
// by the same current turned to +Y: friction holds the grounded chain back. At rest each
// grounded node's friction balances the rest of its load (the pull of its neighbours and
// its drag), which friction can do only up to mu N: the chain settles where the pull no
// longer exceeds mu N, short of where the frictionless chain goes.
struct DraggedChain {
  double groundedShiftY_m = 0.0;  // largest sideways move of a node that ends on the seabed
  double worstPullOverCapacity = 0.0;  // max over grounded nodes at the end of |F_h without friction| / (mu N)
  int grounded = 0;
};

DraggedChain dragChainSideways(double friction) {
  ModelDef def = testing::wireModelDef(25);  // linear law, no waves; made a chain in a current
  def.water.depth_m = 20.0;
  def.current.speed_m_s = 0.5;
  def.seabed.friction = friction;
  SegmentDef& chain = def.line.segments[0];
  chain.name = "chain";
  chain.chain = true;
  chain.length_m = 50.0;
  chain.diameter_m = 0.05;
  chain.mass_per_length_kg_m = 10.0;
  chain.axial_stiffness_N = 1.0e7;
  chain.drag_normal = 1.2;
  chain.damping_Ns = 2.0e4;
  const Model along(def);
  const StaticsResult statics = solveStatics(along);
  EXPECT_TRUE(statics.converged);
  def.current.direction_deg = 90.0;
  const Model sideways(def);
  SimulationDef simulation;
  simulation.duration_s = 300.0;
  simulation.output_dt_s = 1.0;
  simulation.analysis_start_s = 0.0;
  const Frame& first = statics.frame;
  Frame last;
  const std::vector<double> endOnly = {300.0};
  const SimulationResult result =
      simulate(sideways, simulation, statics.state, endOnly, [&](const Frame& frame) {
        last = frame;
        return true;
      });
  EXPECT_EQ(result.status, RunStatus::Completed) << result.failure;
  DraggedChain outcome;
  // The end state's loads with friction off: what friction has to hold.
  ModelDef frictionless = def;
  frictionless.seabed.friction = 0.0;
  const Model loads(frictionless);
  Dynamics dynamics(loads, loads.ocean);
  std::vector<double> y(static_cast<size_t>(loads.stateSize()), 0.0);
  for (int i = 0; i < loads.freeNodeCount(); ++i)
    StateLayout::setPosition(y, i, {last.nodeX_m[i], last.nodeY_m[i], last.nodeZ_m[i]});
  const NodeForces& forces = dynamics.netForces(300.0, y, std::vector<double>(loads.elementCount(), 1.0));
  for (int i = 1; i < loads.freeNodeCount(); ++i) {
    const double penetration_m = last.nodeZ_m[i] - def.water.depth_m;
    if (penetration_m <= 0.0) continue;
    ++outcome.grounded;
    outcome.groundedShiftY_m = std::max(outcome.groundedShiftY_m, std::abs(last.nodeY_m[i] - first.nodeY_m[i]));
    const double capacity_N = friction * def.seabed.stiffness_N_m * penetration_m;
    if (friction > 0.0)
      outcome.worstPullOverCapacity =
          std::max(outcome.worstPullOverCapacity, horizontalLength(forces.force_N[i]) / capacity_N);
  }
  return outcome;
}

TEST(SeabedFriction, ChainDraggedSidewaysSettlesWhereFrictionHoldsIt) {
  const DraggedChain held = dragChainSideways(0.8);
  const DraggedChain free = dragChainSideways(0.0);
  ASSERT_GE(held.grounded, 5);
  ASSERT_GE(free.grounded, 1);
  EXPECT_LT(held.groundedShiftY_m, 0.5 * free.groundedShiftY_m) << held.groundedShiftY_m << " vs " << free.groundedShiftY_m;
  // At rest the pull on every grounded node is within what friction can hold.
  EXPECT_LE(held.worstPullOverCapacity, 1.0);
}

}  // namespace
}  // namespace buoysim

namespace buoysim {
namespace {

// The slack, positively buoyant rope in weak and strong sheared currents, in a plane (a
// power law towards 45 deg) and twisted (a table turning 90 deg): the statics converge.
TEST(Statics3d, ConvergeForTheBuoyantRopeInWeakAndStrongShearedCurrents) {
  for (const double speed_m_s : {0.02, 0.05, 0.15, 0.5, 1.5}) {
    ModelDef power = testing::paperModelDef(speed_m_s);
    power.current.profile = CurrentProfileType::Power;
    power.current.direction_deg = 45.0;
    ModelDef twisted = testing::paperModelDef();
    twisted.current.profile = CurrentProfileType::Table;
    twisted.current.table = {{0.0, speed_m_s, 0.0}, {60.0, speed_m_s, 90.0}};
    for (const ModelDef& def : {power, twisted}) {
      const StaticsResult statics = solveStatics(Model(def));
      EXPECT_TRUE(statics.converged) << toString(def.current.profile) << " at " << speed_m_s << " m/s: residual "
                                     << statics.residual_N;
    }
  }
}

}  // namespace
}  // namespace buoysim
