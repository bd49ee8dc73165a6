// The analytic Jacobian of the line (jacobian.hpp) against forward differences of the
// right-hand side (difference_jacobian.hpp) on states that exercise every stage and branch:
// taut on the virgin curve, unloading on the reload line, slack, on the seabed with friction,
// and in a current crossing the line's plane. The water is waves-free here: the analytic
// Jacobian neglects the water velocity's change with position (jacobian.hpp), which a
// depth-uniform current does not have.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/line/dynamics.hpp"
#include "core/solver/kinematic_matrix.hpp"
#include "core/model/state.hpp"
#include "core/statics/statics.hpp"
#include "dynamics_differences.hpp"
#include "test_models.hpp"

namespace buoysim {
namespace {

constexpr double kTestTime_s = 3.0;  // mid-ramp: a prescribed top is moving and accelerating

struct Case {
  std::string name;
  ModelDef def;
  // Changes the static state (y, maxStrain) into the state under test.
  void (*shape)(const Model& model, std::vector<double>& y, std::vector<double>& maxStrain);
  SinkerMemory sinker = {};  // a sinker's friction history (its hold point)
};

// Velocities that differ from node to node, so that strain rates, drag and friction all vary.
void addVelocities(const Model& model, std::vector<double>& y, double amplitude_m_s) {
  for (int i = 0; i < model.freeNodeCount(); ++i) {
    Vec3 v(amplitude_m_s * std::sin(0.7 * i + 0.3), 0.5 * amplitude_m_s * std::cos(1.3 * i),
           0.8 * amplitude_m_s * std::sin(0.4 * i + 1.1));
    if (model.def.current.direction_deg == 0.0 && model.def.seabed.friction == 0.0) v.y() = 0.0;
    StateLayout::setVelocity(y, i, v);
  }
}

std::vector<double> strainsOf(const Model& model, const std::vector<double>& y) {
  std::vector<double> strain(model.elementCount());
  computeStrains(model, kTestTime_s, y, strain);
  return strain;
}

void tautVirgin(const Model& model, std::vector<double>& y, std::vector<double>& maxStrain) {
  addVelocities(model, y, 0.05);
  const std::vector<double> strain = strainsOf(model, y);
  for (size_t e = 0; e < strain.size(); ++e) maxStrain[e] = strain[e] - 2e-3;  // loading: the virgin curve
}

void unloading(const Model& model, std::vector<double>& y, std::vector<double>& maxStrain) {
  addVelocities(model, y, 0.05);
  const std::vector<double> strain = strainsOf(model, y);
  for (size_t e = 0; e < strain.size(); ++e) maxStrain[e] = strain[e] + 1.5e-3;  // on the reload line
}

// The line drawn in towards the anchor by 3 %: the upper elements go slack.
void slack(const Model& model, std::vector<double>& y, std::vector<double>& maxStrain) {
  for (int i = 0; i < model.freeNodeCount(); ++i) {
    const Vec3 p = StateLayout::position(y, i);
    StateLayout::setPosition(y, i, model.anchor_m + 0.97 * (p - model.anchor_m));
  }
  addVelocities(model, y, 0.05);
  const std::vector<double> strain = strainsOf(model, y);
  for (size_t e = 0; e < strain.size(); ++e) maxStrain[e] = std::max(strain[e], 0.0) + 1e-3;
}

// The heavy wire's lower part rests on the seabed (statics presses it in by its weight over
// K_F); its nodes there slide faster and, every other one, slower than v_c.
void onSeabed(const Model& model, std::vector<double>& y, std::vector<double>&) {
  addVelocities(model, y, 0.05);
  int resting = 0;
  for (int i = 0; i < model.freeNodeCount(); ++i) {
    if (!(StateLayout::position(y, i).z() > model.anchor_m.z())) continue;
    ++resting;
    if (i % 2 == 0) StateLayout::setVelocity(y, i, 0.1 * StateLayout::velocity(y, i));
  }
  EXPECT_GE(resting, 4) << "the wire should rest on the seabed";
}

// Nodes on the bed moving into it and out of it in turn: the damping acts on the first only.
void intoAndOutOfTheBed(const Model& model, std::vector<double>& y, std::vector<double>& maxStrain) {
  onSeabed(model, y, maxStrain);
  for (int i = 0; i < model.freeNodeCount(); ++i) {
    Vec3 v = StateLayout::velocity(y, i);
    v.z() = (i % 3 == 0 ? -1.0 : 1.0) * (0.02 + std::abs(v.z()));
    StateLayout::setVelocity(y, i, v);
  }
}

// The sinker barely moving sideways: the bed's spring and damping ask less than mu N of it.
void sinkerCreeping(const Model& model, std::vector<double>& y, std::vector<double>& maxStrain) {
  intoAndOutOfTheBed(model, y, maxStrain);
  const int s = model.sinkerNode();
  const Vec3 v = StateLayout::velocity(y, s);
  StateLayout::setVelocity(y, s, {1e-3, -5e-4, v.z()});
}

// A sinker, per node and per area: held by the bed (near its static place) and dragged (its
// hold point 1 m behind it, so that the spring asks far more than mu N).
ModelDef sinkerModelDef(bool perArea) {
  ModelDef def = testing::wireModelDef(20);
  def.current.speed_m_s = 0.3;
  def.seabed.friction = 0.6;
  if (perArea) {
    def.seabed.stiffness_Pa_m = 3.0e6;
    def.seabed.damping_Pa_s_m = 3.0e5;
  } else {
    def.seabed.damping_ratio = 0.5;
  }
  def.anchor.type = AnchorType::Sinker;
  def.anchor.mass_kg = 500.0;
  def.anchor.friction = 0.7;
  def.anchor.footprint_m2 = perArea ? 0.5 : 0.0;
  def.anchor.area_m2 = 0.3;
  return def;
}

std::vector<Case> cases() {
  ModelDef still = testing::paperModelDef(0.3, 0.0);
  ModelDef crossing = still;
  crossing.current.direction_deg = 90.0;  // across the static line's X-Z plane
  ModelDef friction = testing::wireModelDef(20);
  friction.seabed.friction = 0.6;
  friction.current.speed_m_s = 0.2;
  ModelDef wire = testing::wireModelDef(20);
  wire.current.speed_m_s = 0.4;
  // Morison drag and directional added mass (C_an 1, C_at 0) below a prescribed top.
  ModelDef fairlead = testing::fairleadModelDef(20);
  ModelDef fairleadCrossing = fairlead;
  fairleadCrossing.current.direction_deg = 90.0;
  fairleadCrossing.line.segments[0].added_mass_axial = 0.4;
  // MoorDyn's damping, which acts on the slack elements too (and pushes where they shorten).
  ModelDef fairleadMoorDyn = fairlead;
  fairleadMoorDyn.line.segments[0].damping_acts = DampingActs::Always;
  ModelDef damped = friction;
  damped.seabed.stiffness_Pa_m = 3.0e6;  // MoorDyn's kBot and cBot on each node's d l
  damped.seabed.damping_Pa_s_m = 3.0e5;
  ModelDef dampedRatio = friction;
  dampedRatio.seabed.damping_ratio = 0.8;
  ModelDef windy = crossing;  // the wind on the point buoy's dry side, across the current
  windy.wind.speed_m_s = 18.0;
  windy.wind.direction_deg = 40.0;
  const SinkerMemory draggedBack{-1.0, 0.0, 0.0};
  std::vector<Case> sinkers = {{"sinker held, per node", sinkerModelDef(false), sinkerCreeping},
                               {"sinker held, per area", sinkerModelDef(true), sinkerCreeping},
                               {"sinker dragged, per node", sinkerModelDef(false), intoAndOutOfTheBed, draggedBack},
                               {"sinker dragged, per area", sinkerModelDef(true), intoAndOutOfTheBed, draggedBack}};
  std::vector<Case> all = {{"taut", still, tautVirgin},       {"unloading", still, unloading}, {"slack", still, slack},
          {"seabed", friction, onSeabed},   {"crossing", crossing, tautVirgin}, {"wire", wire, tautVirgin},
          {"fairlead", fairlead, tautVirgin}, {"fairlead crossing", fairleadCrossing, tautVirgin},
          {"fairlead slack", fairlead, slack},       {"fairlead slack, damping always", fairleadMoorDyn, slack},
          {"seabed per area, damped", damped, intoAndOutOfTheBed},
          {"seabed per node, damping ratio", dampedRatio, intoAndOutOfTheBed},
          {"wind on the buoy", windy, tautVirgin}};
  all.insert(all.end(), sinkers.begin(), sinkers.end());
  return all;
}

TEST(AnalyticJacobian, MatchesDifferenceQuotientsOnEveryStage) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const Model model(c.def);
    // The 2-D static line of a current along +X (statics of the case's own current would turn it).
    ModelDef alongX = c.def;
    alongX.current.direction_deg = 0.0;
    const StaticsResult statics = solveStatics(Model(alongX));
    ASSERT_TRUE(statics.converged);
    std::vector<double> y = statics.state.y;
    std::vector<double> maxStrain = statics.state.maxStrain;
    c.shape(model, y, maxStrain);

    Dynamics dynamics(model, model.ocean);
    dynamics.setSinkerMemory(c.sinker);
    const double t_s = kTestTime_s;
    const int n = model.freeNodeCount();
    KinematicMatrix analytic(n, 3), difference(n, 3);
    analytic.qv = 1.0;
    dynamics.jacobian(t_s, y, maxStrain, analytic);

    ASSERT_TRUE(testing::differencesOfDynamics(dynamics, t_s, y, maxStrain, difference));
    if (model.hasSinker) {  // the state is in the branch the case names
      const int s = model.sinkerNode();
      const bool dragged = c.sinker.holdX_m != 0.0;
      EXPECT_EQ(sinkerContact(model, c.sinker, StateLayout::position(y, s), StateLayout::velocity(y, s),
                              SinkerFriction::Limited)
                    .sliding,
                dragged);
    }

    // Entries are compared with the scale of their row's position or velocity blocks (the
    // rope's stiffness dwarfs the drag's position terms). Forward differences are good to
    // ~1e-7 of that scale in the position columns; in the velocity columns their steps of
    // 1e-10-1e-9 m/s against accelerations of tens of m/s^2 leave round-off of ~1e-4 of it.
    const int size = model.stateSize();
    double worst = 0.0;
    for (int row = 0; row < size; ++row) {
      if (row % 6 < 3) continue;  // q rows: exact in both
      double positionScale = 0.0, velocityScale = 0.0;
      for (int column = 0; column < size; ++column) {
        double& scale = column % 6 < 3 ? positionScale : velocityScale;
        scale = std::max(scale, std::abs(difference.element(row, column)));
      }
      for (int column = 0; column < size; ++column) {
        const bool positionColumn = column % 6 < 3;
        const double scale = positionColumn ? positionScale : velocityScale;
        // A sinker stands millimetres from X = Y = 0, where the quotients' step (1.5e-8 x its
        // floor of 1e-3 m) leaves round-off of ~5e-5 of the scale.
        const bool nearZero = positionColumn && model.hasSinker && column / 6 == model.sinkerNode() &&
                              std::abs(y[column]) < 1e-2;
        const double tolerance = positionColumn ? (nearZero ? 2e-4 : 1e-5) : 1e-3;
        const double a = analytic.element(row, column), d = difference.element(row, column);
        const double error = std::abs(a - d) / (scale + 1e-12);
        worst = std::max(worst, error);
        EXPECT_LT(error, tolerance) << "row " << row << " column " << column << ": analytic " << a << ", differences " << d;
      }
    }
    EXPECT_GT(worst, 0.0);  // the two are computed independently
  }
}

// A line along +X in a current along +X: no entry couples Y to X or Z (so Y stays exactly 0).
TEST(AnalyticJacobian, KeepsAVerticalPlaneLineInItsPlane) {
  const Model model(testing::paperModelDef(0.3, 1.0));
  const StaticsResult statics = solveStatics(model);
  ASSERT_TRUE(statics.converged);
  std::vector<double> y = statics.state.y;
  std::vector<double> maxStrain = statics.state.maxStrain;
  tautVirgin(model, y, maxStrain);
  Dynamics dynamics(model, model.ocean);
  KinematicMatrix analytic(model.freeNodeCount(), 3);
  dynamics.jacobian(7.0, y, maxStrain, analytic);
  for (int row = 0; row < model.stateSize(); ++row)
    for (int column = 0; column < model.stateSize(); ++column) {
      const bool rowY = row % 3 == 1, columnY = column % 3 == 1;
      if (rowY != columnY) {
        EXPECT_EQ(analytic.element(row, column), 0.0) << row << ", " << column;
      }
    }
}

}  // namespace
}  // namespace buoysim
