// A spar on its line, through the statics and the implicit dynamics (the head block of the
// state, KinematicMatrix's head reach): the statics are the dynamics' rest, the current heels
// the spar the way its moment balance says, and the run in waves stays finite.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/line/dynamics.hpp"
#include "core/model/state.hpp"
#include "core/simulation.hpp"
#include "core/statics/statics.hpp"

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

}  // namespace
}  // namespace buoysim
