// A spar on its line, through the statics and the implicit dynamics (the head block of the
// state, KinematicMatrix's head reach): the statics are the dynamics' rest, the current heels
// the spar the way its moment balance says, and the run in waves stays finite.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>
#include <numbers>

#include "core/line/dynamics.hpp"
#include "core/model/state.hpp"
#include "core/simulation.hpp"
#include "core/statics/statics.hpp"
#include "run_frames.hpp"

namespace buoysim {
namespace {

// A 1.2 m spar on 30 m of 20 mm chain in 20 m of water.
ModelDef sparOnChain(double current_m_s, double waveHeight_m) {
  ModelDef def;
  def.water.depth_m = 20.0;
  def.waves.type = waveHeight_m > 0.0 ? WaveType::Airy : WaveType::None;
  def.waves.height_m = waveHeight_m;
  def.waves.period_s = 6.0;
  def.waves.ramp_s = 6.0;
  def.current.speed_m_s = current_m_s;
  def.buoy.model = BuoyModelType::Spar;
  def.buoy.mass_kg = 1500.0;
  CylinderDef hull;
  hull.length_m = 6.0;
  hull.diameter_m = 1.2;
  def.buoy.cylinders = {hull};
  def.buoy.centre_of_mass_m = 0.5;
  def.buoy.radius_of_gyration_m = 1.5;
  def.buoy.yaw_radius_of_gyration_m = 0.4;
  def.buoy.padeye_m = 0.0;
  SegmentDef chain;
  chain.law = TensionLaw::Linear;
  chain.chain = true;
  chain.length_m = 30.0;
  chain.diameter_m = 0.036;  // volume-equivalent of 20 mm studless chain
  chain.mass_per_length_kg_m = 8.0;
  chain.specific_gravity = 7.8;
  chain.axial_stiffness_N = 3.4e7;
  chain.damping_Ns = 1.0e5;
  def.line.segments = {chain};
  def.line.elements = 15;
  def.seabed.friction = 0.0;
  return def;
}

TEST(SparOnLine, StaticsHeelDownstreamAndAreTheDynamicsRest) {
  const Model model(sparOnChain(0.5, 0.0));
  ASSERT_TRUE(model.hasSpar);
  const StaticsResult statics = solveStatics(model);
  ASSERT_TRUE(statics.converged) << statics.residual_N;
  const double pitch = statics.state.y[SparStateLayout::kPitch];
  // The current's drag on the hull above the padeye, held by the chain at the keel, turns the
  // top downstream (+X): a negative pitch about Y tilts the axis e = -R z towards +X.
  const Vec3 axis = -eulerRotation(Vec3(statics.state.y[0], pitch, 0.0)).col(2);
  EXPECT_GT(axis.x(), 0.01);
  EXPECT_NEAR(axis.y(), 0.0, 1e-9);
  // The frame's account of it: tilt and heel direction from the axis, the deck's (the hull's
  // top, 6 m) rim R sin(tilt) below its centre, (6 - s_wl) cos(tilt) above the calm surface.
  ASSERT_TRUE(statics.frame.spar.has_value());
  const Frame::Spar& report = *statics.frame.spar;
  const double tilt = std::acos(-axis.z());
  EXPECT_NEAR(report.tilt_deg, tilt * 180.0 / std::numbers::pi, 1e-9);
  EXPECT_NEAR(report.heelDirection_deg, 0.0, 1e-9);  // downstream, +X
  const double waterline_m = statics.frame.buoyDraft_m;
  EXPECT_NEAR(report.freeboard_m, (6.0 - waterline_m) * std::cos(tilt) - 0.6 * std::sin(tilt), 1e-9);
  EXPECT_NEAR(report.wettedFraction, waterline_m / 6.0, 1e-12);
  EXPECT_TRUE(report.lightVisible);

  SimulationDef simulation;
  simulation.duration_s = 20.0;
  simulation.output_dt_s = 1.0;
  simulation.integrator.method = IntegratorMethod::Bdf2;
  simulation.integrator.rtol = 1e-7;
  simulation.integrator.atol = 1e-7;
  std::vector<Frame> frames;
  const SimulationResult run = simulate(model, simulation, statics.state, outputGrid(simulation), [&](const Frame& f) {
    frames.push_back(f);
    return true;
  });
  ASSERT_EQ(run.status, RunStatus::Completed) << run.failure;
  const Frame& first = frames.front();
  const Frame& last = frames.back();
  EXPECT_NEAR(last.nodeX_m[0], first.nodeX_m[0], 1e-4);
  EXPECT_NEAR(last.nodeZ_m[0], first.nodeZ_m[0], 1e-4);
  EXPECT_NEAR(last.elementTension_N[0], first.elementTension_N[0], 1e-3 * first.elementTension_N[0]);
}

TEST(SparOnLine, RunsInWavesAndPitchesWithThem) {
  const Model model(sparOnChain(0.5, 1.0));
  const StaticsResult statics = solveStatics(model);
  ASSERT_TRUE(statics.converged);
  SimulationDef simulation;
  simulation.duration_s = 30.0;
  simulation.output_dt_s = 0.1;
  simulation.integrator.method = IntegratorMethod::Bdf2;
  simulation.integrator.rtol = 1e-6;
  simulation.integrator.atol = 1e-6;
  double smallestZ = 1e9, largestZ = -1e9;
  const SimulationResult run =
      simulate(model, simulation, statics.state, outputGrid(simulation), [&](const Frame& f) {
        if (f.time_s > 15.0) {
          smallestZ = std::min(smallestZ, f.nodeZ_m[0]);
          largestZ = std::max(largestZ, f.nodeZ_m[0]);
        }
        return true;
      });
  ASSERT_EQ(run.status, RunStatus::Completed) << run.failure;
  // Its heave period (2.5 s) is well below the wave's 6 s: it follows the 1 m wave, a little more
  // than the wave near its keel (the Froude-Krylov pressure there is 0.86 of the surface's,
  // amplified by (1 - (T_n / T)^2)^-1 = 1.2). Counting the instantaneous surface's head twice,
  // in the strips' buoyancy and the keel's pressure, doubled it (2.25 m).
  EXPECT_GT(largestZ - smallestZ, 0.8);
  EXPECT_LT(largestZ - smallestZ, 1.3);
}

std::vector<Frame> run(const Model& model, double duration_s, double rtol) {
  SimulationDef simulation;
  simulation.duration_s = duration_s;
  simulation.output_dt_s = 0.5;
  simulation.integrator.method = IntegratorMethod::Bdf2;
  simulation.integrator.rtol = rtol;
  simulation.integrator.atol = rtol;
  return testing::framesFromStatics(model, simulation);
}

// Rotating the waves, the current and the wind about the anchor's vertical rotates the motion:
// the padeye's track turns with them, its depth and the line's tension stay (to the integration's
// tolerance: the Euler angles themselves differ, the tilt's error group does not). At rtol 1e-8
// this run's BDF2 steps collapse at t = 9.3 s, where the chain's element 13 goes taut: its
// damping, which acts only while taut (eq. 14), switches on with the strain rate's 2.7 kN, a
// jump no step of min_step_s passes at that tolerance (with damping_acts: always it completes).
TEST(SparOnLine, RotatingTheSceneRotatesTheResults) {
  ModelDef def = sparOnChain(0.5, 1.0);
  def.line.segments[0].length_m = 25.0;  // none of it on the bed, where a frictionless chain has no lateral stiffness
  def.wind.speed_m_s = 5.0;  // 4.6 m of the 1.2 m hull stand dry: 15 m/s would heel it by 60 deg
  def.wind.direction_deg = 20.0;  // across the current: the statics must leave its plane
  def.waves.direction_deg = 10.0;
  def.current.direction_deg = -15.0;
  const std::vector<Frame> base = run(Model(def), 20.0, 1e-7);
  const double turn_deg = 37.0;
  def.waves.direction_deg += turn_deg;
  def.current.direction_deg += turn_deg;
  def.wind.direction_deg += turn_deg;
  const std::vector<Frame> turned = run(Model(def), 20.0, 1e-7);
  ASSERT_EQ(base.size(), turned.size());
  const double c = std::cos(turn_deg * std::numbers::pi / 180.0), s = std::sin(turn_deg * std::numbers::pi / 180.0);
  for (size_t k = 0; k < base.size(); ++k) {
    const double x = base[k].nodeX_m[0], y = base[k].nodeY_m[0];
    EXPECT_NEAR(turned[k].nodeX_m[0], c * x - s * y, 2e-5) << "t = " << base[k].time_s;
    EXPECT_NEAR(turned[k].nodeY_m[0], s * x + c * y, 2e-5) << "t = " << base[k].time_s;
    EXPECT_NEAR(turned[k].nodeZ_m[0], base[k].nodeZ_m[0], 2e-5) << "t = " << base[k].time_s;
    // The chain's EA turns the positions' 1e-7 tolerance into about 2 N of tension.
    EXPECT_NEAR(turned[k].elementTension_N[0], base[k].elementTension_N[0], 2e-3 * base[k].elementTension_N[0]);
  }
}

// In still water with no current or wind the spar stands exactly upright, at rest, over the
// chain that hangs straight down from its keel: roll and pitch are zero to the bit.
TEST(SparOnLine, StandsExactlyUprightInStillWater) {
  const Model model(sparOnChain(0.0, 0.0));
  const StaticsResult statics = solveStatics(model);
  ASSERT_TRUE(statics.converged);
  EXPECT_EQ(statics.state.y[SparStateLayout::kRoll], 0.0);
  EXPECT_EQ(statics.state.y[SparStateLayout::kPitch], 0.0);
  EXPECT_EQ(statics.frame.nodeX_m[0], 0.0);
}

// The limit in which a spar is the paper's point buoy: one cylinder, upright, in pure heave on a
// line that hangs straight down (still water, the buoy pushed down 0.1 m and let go), with no
// added mass and the point buoy's vertical drag on the keel face. The two then obey the same
// equation, m Z'' = m g - rho g A s - 1/2 rho C A |Z'| Z' + the line's pull, and their heave
// agrees to the integration's tolerance; any tilt or horizontal coupling would show here.
// The chain hangs straight down (still water) with its surplus piled on the bed.
TEST(SparOnLine, OneUprightCylinderHeavesAsThePointBuoy) {
  ModelDef spar = sparOnChain(0.0, 0.0);
  spar.buoy.cylinders[0].added_mass_normal = 0.0;
  spar.buoy.cylinders[0].added_mass_axial = 0.0;
  spar.buoy.cylinders[0].drag_axial = 1.2;
  ModelDef point = spar;
  point.buoy = BuoyDef{};
  point.buoy.mass_kg = spar.buoy.mass_kg;
  point.buoy.diameter_m = 1.2;
  point.buoy.height_m = 6.0;
  point.buoy.drag_z = 1.2;
  point.buoy.added_mass_kg = 0.0;
  std::vector<std::vector<double>> heave;
  for (const ModelDef& def : {spar, point}) {
    const Model model(def);
    StaticsResult statics = solveStatics(model);
    ASSERT_TRUE(statics.converged);
    // The hanging chain with the buoy, down 0.1 m: the element onto the pile on the bed goes slack.
    const std::span<double> line = lineState(model, statics.state.y);
    for (int i = 0; i < model.freeNodeCount(); ++i)
      if (StateLayout::position(line, i).z() < model.anchor_m.z() - 0.5) line[StateLayout::kPerNode * i + StateLayout::kZ] += 0.1;
    SimulationDef simulation;
    simulation.duration_s = 10.0;
    simulation.output_dt_s = 0.25;
    simulation.integrator.method = IntegratorMethod::Bdf2;
    simulation.integrator.rtol = simulation.integrator.atol = 1e-9;
    heave.emplace_back();
    const SimulationResult result =
        simulate(model, simulation, statics.state, outputGrid(simulation), [&](const Frame& f) {
          heave.back().push_back(f.nodeZ_m[0]);
          return true;
        });
    ASSERT_EQ(result.status, RunStatus::Completed) << result.failure;
  }
  ASSERT_EQ(heave[0].size(), heave[1].size());
  double range = 0.0;
  for (size_t k = 0; k < heave[0].size(); ++k) {
    EXPECT_NEAR(heave[0][k], heave[1][k], 1e-5) << "sample " << k;
    range = std::max(range, std::abs(heave[1][k] - heave[1].back()));
  }
  EXPECT_GT(range, 0.05);  // it did heave
}

// The point buoy in a wind and still water (issue 21: the point model's new load): the line's
// horizontal pull at the buoy balances 1/2 rho_air C_X D_b (H_b - s) U^2 on the dry side.
TEST(PointBuoyWind, TheStaticPullIsTheDrySidesDrag) {
  ModelDef def = sparOnChain(0.0, 0.0);
  def.buoy = BuoyDef{};
  def.buoy.mass_kg = 1500.0;
  def.buoy.diameter_m = 1.2;
  def.buoy.height_m = 6.0;
  def.buoy.drag_x = 1.1;
  def.wind.speed_m_s = 15.0;
  def.wind.direction_deg = 30.0;
  def.line.segments[0].length_m = 25.0;  // clear of the bed
  const Model model(def);
  const StaticsResult statics = solveStatics(model);
  ASSERT_TRUE(statics.converged) << statics.residual_N;
  const Frame& f = statics.frame;
  const Vec3 chord(f.nodeX_m[1] - f.nodeX_m[0], f.nodeY_m[1] - f.nodeY_m[0], f.nodeZ_m[1] - f.nodeZ_m[0]);
  const Vec3 pull_N = f.elementTension_N[0] * chord.normalized();
  const double drag_N = 0.5 * 1.225 * 1.1 * 1.2 * (6.0 - f.buoyDraft_m) * 15.0 * 15.0;
  // The pull's horizontal part: the wind's drag, less the half element's own (still water: none).
  EXPECT_NEAR(std::hypot(pull_N.x(), pull_N.y()), drag_N, 1e-6 * drag_N);
  EXPECT_NEAR(std::atan2(-pull_N.y(), -pull_N.x()) * 180.0 / std::numbers::pi, 30.0, 1e-6);
}

}  // namespace
}  // namespace buoysim
