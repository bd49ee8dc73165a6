// A line driven from its top (top_motion.hpp) with Morison drag (morison_drag.hpp), against
// independent truths: the static equilibrium, the closed forms of the drag on a straight line,
// energy conservation, and the convergence of a tabulated track and of a snatch load.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <numbers>
#include <numeric>
#include <vector>

#include "core/line/dynamics.hpp"
#include "core/line/morison_drag.hpp"
#include "core/simulation.hpp"
#include "core/model/state.hpp"
#include "core/statics/statics.hpp"
#include "core/model/top_motion.hpp"
#include "run_frames.hpp"
#include "test_models.hpp"

namespace buoysim {
namespace {

std::vector<Frame> run(const Model& model, const SimulationDef& simulation) {
  return testing::framesFromStatics(model, simulation);
}

SimulationDef simulationOf(double duration_s, double rtol, IntegratorMethod method = IntegratorMethod::Bdf2) {
  SimulationDef simulation;
  simulation.duration_s = duration_s;
  simulation.output_dt_s = 0.05;
  simulation.analysis_start_s = 0.0;
  simulation.integrator.method = method;
  simulation.integrator.rtol = simulation.integrator.atol = rtol;
  return simulation;
}

TEST(PrescribedTop, HeldStillKeepsTheStaticFairleadForce) {
  ModelDef def = testing::fairleadModelDef(20);
  def.top.motion = TopMotionType::Sinusoid;  // every amplitude 0: held at its mean
  def.waves.type = WaveType::None;
  const Model model(def);
  const StaticsResult statics = solveStatics(model);
  ASSERT_TRUE(statics.converged);
  const auto& f0 = statics.frame.fairleadForce_N;
  EXPECT_NEAR(statics.frame.nodeX_m[0], 34.0, 1e-12);
  EXPECT_NEAR(statics.frame.nodeZ_m[0], 0.0, 1e-12);
  // The whole line in balance: fairlead load + anchor load = net weight + drag of the line.
  Dynamics dynamics(model, model.ocean.withoutWaves());
  const NodeForces& forces = dynamics.netForces(0.0, statics.state.y, statics.state.maxStrain);
  const Vec3 anchorLoad_N = forces.force_N.back();
  double netWeight_N = 0.0;
  for (double w : model.netWeight_N) netWeight_N += w;
  const Vec3 fairlead_N(f0[0], f0[1], f0[2]);
  Vec3 drag_N = Vec3::Zero();
  for (int e = 0; e < model.elementCount(); ++e)
    drag_N += morisonDrag_N(model.dragFactor_kg_m2[e], model.axialDragFactor_kg_m2[e], dynamics.kinematics().length_m[e],
                            dynamics.kinematics().tangent[e], dynamics.kinematics().relativeVelocity_m_s[e]);
  const Vec3 imbalance_N = fairlead_N + anchorLoad_N - drag_N - Vec3(0.0, 0.0, netWeight_N);
  EXPECT_LT(imbalance_N.norm(), 1e-6 * fairlead_N.norm());
  for (const Frame& frame : run(model, simulationOf(20.0, 1e-7))) {
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(frame.fairleadForce_N[c], f0[c], 1e-4) << "t = " << frame.time_s;
    ASSERT_NEAR(frame.topTension_N(), statics.frame.topTension_N(), 1e-4);
  }
}

// p(t) = p0 + r(t) A sin(omega t) in X and Z, and a table of q(t) = p0 + A sin(omega t) (with
// its exact velocities) at steps h, h/2, h/4: the cubic Hermite track errs by O(h^4) in position
// and O(h^3) in velocity, and the tensions follow.
// An airy_particle top in deep water (kh ~ 1000, where cosh and sinh overflow) rides the
// deep-water orbit: a circle of radius a e^{-kZ}, run at omega.
TEST(PrescribedTop, AiryParticleInDeepWaterRidesTheCircularOrbit) {
  WaterDef water;
  water.depth_m = 1000.0;
  WaveDef waves;
  waves.type = WaveType::Airy;
  waves.height_m = 0.2;
  waves.period_s = 2.0;
  waves.ramp_s = 0.0;
  const Ocean ocean(water, waves, CurrentDef{});
  ASSERT_GT(ocean.waveNumber_rad_m() * water.depth_m, 710.0);
  TopDef def;
  def.type = TopType::Prescribed;
  def.motion = TopMotionType::AiryParticle;
  def.mean_x_m = 3.0;
  def.mean_z_m = 0.5;
  const TopMotion top(def, ocean);
  const double radius_m = 0.1 * std::exp(-ocean.waveNumber_rad_m() * 0.5);
  const double omega = ocean.angularFrequency_rad_s();
  for (double t_s : {0.0, 0.3, 1.1, 7.7}) {
    const TopKinematics at = top.at(t_s);
    const Vec3 offset_m = at.position_m - Vec3(3.0, 0.0, 0.5);
    EXPECT_NEAR(offset_m.norm(), radius_m, 1e-12 * radius_m + 1e-15) << t_s;
    EXPECT_NEAR(at.velocity_m_s.norm(), omega * radius_m, 1e-12) << t_s;
    EXPECT_NEAR(at.acceleration_m_s2.norm(), omega * omega * radius_m, 1e-11) << t_s;
    EXPECT_EQ(top.path(t_s).position_m, at.position_m);
  }
}

TEST(PrescribedTop, TableOfASinusoidConvergesToTheSinusoid) {
  ModelDef def = testing::fairleadModelDef(20);
  def.waves.type = WaveType::None;
  def.top.motion = TopMotionType::Sinusoid;
  def.top.ramp_s = 10.0;
  def.top.x = {0.3, 10.0, 0.0};
  def.top.z = {0.3, 10.0, 0.0};
  const SimulationDef simulation = simulationOf(30.0, 1e-9);
  const std::vector<Frame> exact = run(Model(def), simulation);
  std::vector<double> errors_N;
  for (double step_s : {1.0, 0.5, 0.25}) {
    ModelDef tabled = def;
    tabled.top.motion = TopMotionType::Table;
    const double omega = 2.0 * std::numbers::pi / 10.0;
    for (double t = 0.0; t <= 30.0 + 1e-9; t += step_s) {
      tabled.top.table.time_s.push_back(t);
      tabled.top.table.position_m.emplace_back(34.0 + 0.3 * std::sin(omega * t), 0.0, 0.3 * std::sin(omega * t));
      tabled.top.table.velocity_m_s.emplace_back(0.3 * omega * std::cos(omega * t), 0.0, 0.3 * omega * std::cos(omega * t));
    }
    const std::vector<Frame> frames = run(Model(tabled), simulation);
    ASSERT_EQ(frames.size(), exact.size());
    double worst_N = 0.0;
    for (size_t k = 0; k < frames.size(); ++k)
      worst_N = std::max(worst_N, std::abs(frames[k].topTension_N() - exact[k].topTension_N()));
    std::printf("table every %.2f s: largest top-tension difference %.3e N\n", step_s, worst_N);
    errors_N.push_back(worst_N);
  }
  EXPECT_LT(errors_N[0], 5.0);  // already close at 10 rows a period
  for (size_t i = 1; i < errors_N.size(); ++i) {
    const double order = std::log2(errors_N[i - 1] / errors_N[i]);
    EXPECT_GT(order, 2.5) << "halving the step from " << errors_N[i - 1] << " N to " << errors_N[i] << " N";
  }
}

// A straight element at angle theta to a uniform flow U: normal drag 1/2 rho C_dn d L (U sin theta)^2
// across it, axial 1/2 rho C_dt pi d L (U cos theta)^2 along it (the areas MoorDyn's docs state).
TEST(MorisonDrag, StraightLineAtAnAngleMatchesTheClosedForms) {
  const double rho = 1025.0, d = 0.02, cdn = 1.2, cdt = 0.008, u = 0.5, length = 70.0;
  for (double theta_deg : {5.0, 20.0, 45.0, 70.0, 90.0}) {
    const double theta = theta_deg * std::numbers::pi / 180.0;
    ModelDef def = testing::fairleadModelDef(20);
    def.waves.type = WaveType::None;
    def.top.motion = TopMotionType::Sinusoid;
    def.current.speed_m_s = u;
    def.line.segments[0].specific_gravity = 1.0;  // no net weight: the forces are the drag alone
    // The line straight and unstretched from the anchor at angle theta above the flow (+X).
    const Vec3 along(std::cos(theta), 0.0, -std::sin(theta));  // from the anchor up towards the top
    def.top.mean_x_m = length * along.x();
    def.top.mean_z_m = 60.0 + length * along.z();
    const Model model(def);
    std::vector<double> y(model.stateSize(), 0.0), memory(model.elementCount(), 0.0);
    for (int i = 0; i < model.elementCount(); ++i)
      StateLayout::setPosition(y, i, model.anchor_m + (length - model.nodeArc_m[i]) * along);
    Dynamics dynamics(model, model.ocean);
    const NodeForces& forces = dynamics.netForces(0.0, y, memory);
    Vec3 total_N = Vec3::Zero();
    for (const Vec3& f : forces.force_N) total_N += f;
    const double normal_N = 0.5 * rho * cdn * d * length * std::pow(u * std::sin(theta), 2);
    const double axial_N = 0.5 * rho * cdt * std::numbers::pi * d * length * std::pow(u * std::cos(theta), 2);
    const Vec3 normalDirection(std::sin(theta), 0.0, std::cos(theta));  // the flow's part across the line
    EXPECT_NEAR(total_N.dot(normalDirection), normal_N, 1e-9 * (1.0 + normal_N)) << theta_deg;
    EXPECT_NEAR(total_N.dot(along), axial_N, 1e-9 * (1.0 + axial_N)) << theta_deg;
    EXPECT_NEAR(total_N.y(), 0.0, 1e-12);
  }
}

// Without drag and damping, the line's energy (kinetic, elastic, weight less buoyancy) changes
// only by the work the moving top does on it, and stays constant once the top has stopped.
TEST(PrescribedTop, EnergyIsConservedOnceTheTopStops) {
  ModelDef def = testing::fairleadModelDef(10);
  def.waves.type = WaveType::None;
  def.current.speed_m_s = 0.0;
  SegmentDef& rope = def.line.segments[0];
  rope.drag_normal = rope.drag_axial = 0.0;
  rope.added_mass_normal = rope.added_mass_axial = 1.0;  // isotropic: M constant, energy exact
  rope.damping_Ns = 0.0;
  def.top.motion = TopMotionType::Table;
  def.top.ramp_s = 0.0;
  for (int k = 0; k <= 20; ++k) {  // 1 m towards +X over 10 s, starting and ending at rest
    const double t = 0.5 * k, w = std::numbers::pi / 10.0;
    def.top.table.time_s.push_back(t);
    def.top.table.position_m.emplace_back(34.0 + 0.5 * (1.0 - std::cos(w * t)), 0.0, 0.0);
    def.top.table.velocity_m_s.emplace_back(0.5 * w * std::sin(w * t), 0.0, 0.0);
  }
  const Model model(def);
  SimulationDef simulation = simulationOf(20.0, 1e-10, IntegratorMethod::Dopri5);
  simulation.output_dt_s = 0.001;  // velocities by central differences, good to (omega dt)^2 / 6
  const std::vector<Frame> frames = run(model, simulation);
  const auto energy_J = [&](const Frame& frame, const Frame& before, const Frame& after) {
    double e = 0.0;
    for (int i = 1; i < model.elementCount(); ++i) {  // the top node moves as told: not the line's
      const Vec3 v((after.nodeX_m[i] - before.nodeX_m[i]), (after.nodeY_m[i] - before.nodeY_m[i]),
                   (after.nodeZ_m[i] - before.nodeZ_m[i]));
      const double dt = after.time_s - before.time_s;
      const double w_N = 0.5 * (model.netWeight_N[i - 1] + model.netWeight_N[i]);
      e += 0.5 * model.nodeMass_kg[i] * v.squaredNorm() / (dt * dt) - w_N * frame.nodeZ_m[i];
    }
    for (int k = 0; k < model.elementCount(); ++k) {
      const double strain = std::max(frame.elementStrain[k], 0.0);
      e += 0.5 * model.axialStiffness_N[k] * model.restLength_m[k] * strain * strain;
    }
    return e;
  };
  std::vector<double> after_J;
  for (size_t k = 1; k + 1 < frames.size(); ++k)
    if (frames[k].time_s > 12.0) after_J.push_back(energy_J(frames[k], frames[k - 1], frames[k + 1]));
  ASSERT_GT(after_J.size(), 100u);
  const double mean_J = std::accumulate(after_J.begin(), after_J.end(), 0.0) / static_cast<double>(after_J.size());
  double spread_J = 0.0;
  for (double e : after_J) spread_J = std::max(spread_J, std::abs(e - mean_J));
  const double before_J = energy_J(frames[1], frames[0], frames[2]);
  EXPECT_GT(std::abs(mean_J - before_J), 1.0) << "the moving top must have done work on the line";
  EXPECT_LT(spread_J, 2e-3 * std::abs(mean_J - before_J));
}

// The fairlead_airy system goes slack at every trough and snatches taut at the crest: the
// peak tension stays finite (a few times the static) and converges as the steps are refined
// by tightening the tolerance (the snatch's impact is resolved, not a numerical spike), with
// the paper's damping (taut elements only) and with damping at every strain (as MoorDyn's).
class SnatchUnderDamping : public ::testing::TestWithParam<DampingActs> {};

TEST_P(SnatchUnderDamping, PeakIsFiniteAndConvergesUnderStepRefinement) {
  ModelDef def = testing::fairleadModelDef(20);
  def.line.segments[0].damping_acts = GetParam();
  const Model model(def);
  const double static_N = solveStatics(model).frame.topTension_N();
  std::vector<double> peaks_N;
  for (double rtol : {1e-4, 1e-5, 1e-6, 1e-7}) {
    double peak_N = 0.0, slack_s = 0.0;
    const std::vector<Frame> frames = run(model, simulationOf(60.0, rtol));
    for (const Frame& frame : frames) {
      if (frame.time_s < 20.0) continue;
      peak_N = std::max(peak_N, frame.topTension_N());
      if (frame.topTension_N() == 0.0) slack_s += 0.05;
    }
    EXPECT_GT(slack_s, 1.0) << "the line must go slack for a snatch";
    peaks_N.push_back(peak_N);
    std::printf("snatch, damping %s: rtol %.0e  peak top tension %.3f N  slack %.2f s of 40 s\n",
                toString(GetParam()), rtol, peak_N, slack_s);
  }
  for (double peak_N : peaks_N) EXPECT_TRUE(std::isfinite(peak_N) && peak_N < 6.0 * static_N) << peak_N;
  const double finest_N = peaks_N.back();
  for (size_t i = 0; i + 2 < peaks_N.size(); ++i)
    EXPECT_GT(std::abs(peaks_N[i] - finest_N), std::abs(peaks_N[i + 1] - finest_N)) << "refinement " << i;
  EXPECT_LT(std::abs(peaks_N[2] - finest_N), 5e-3 * finest_N);
}

INSTANTIATE_TEST_SUITE_P(PrescribedTop, SnatchUnderDamping,
                         ::testing::Values(DampingActs::WhileTaut, DampingActs::Always),
                         [](const auto& testInfo) { return std::string(toString(testInfo.param)); });

}  // namespace
}  // namespace buoysim
