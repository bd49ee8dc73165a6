// The loads' peaks between output samples (SimulationResult::topTensionAtSteps): one element's
// tension from its ends alone is the frame's to the last bit, in every kind of scene; and the
// peaks at the integrator's steps of a snatching chain are the peaks a record sampled 200x
// more densely finds, where the scene's coarse samples miss them.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "core/line/dynamics.hpp"
#include "core/model/state.hpp"
#include "core/simulation.hpp"
#include "core/statics/statics.hpp"
#include "scene/scene_loader.hpp"

namespace buoysim {
namespace {

// elementTensionAt_N against a frame at the same (t, y): the statics' state with every
// coordinate and velocity jittered (so that elements stretch, slacken and damp), and the
// memory set to the strains reached (so that rope elements sit on their reload lines).
void expectTheFramesTensions(const std::string& path, std::vector<std::string> overrides) {
  const SceneDef scene = loadScene(path, overrides);
  const Model model(scene.model);
  const StaticsResult statics = solveStatics(model);
  ASSERT_TRUE(statics.converged) << path;
  Dynamics dynamics(model, model.ocean);
  std::mt19937 random(7);
  std::normal_distribution<double> jitter(0.0, 1.0);
  const auto line = static_cast<std::size_t>(model.lineStateOffset());
  int taut = 0, slack = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> y = statics.state.y;
    // 2 cm in position and 0.2 m/s in velocity on the line's nodes: some elements go slack.
    for (std::size_t k = line; k < y.size(); ++k)
      y[k] += (((k - line) % StateLayout::kPerNode) < 3 ? 0.02 : 0.2) * jitter(random);
    std::vector<double> maxStrain = statics.state.maxStrain;
    for (double& m : maxStrain) m *= 1.0 + 0.05 * trial / 20.0;
    const double t_s = 3.7 + trial;
    const Frame frame = captureFrame(dynamics, t_s, y, maxStrain);
    for (int e = 0; e < model.elementCount(); ++e) {
      const double tension_N = elementTensionAt_N(model, t_s, y, maxStrain, e);
      EXPECT_EQ(tension_N, frame.elementTension_N[e]) << path << " element " << e << " trial " << trial;
      (tension_N > 0.0 ? taut : slack) += 1;
    }
  }
  EXPECT_GT(taut, 0) << path;
  EXPECT_GT(slack, 0) << path << ": the jitter should slacken some elements";
}

TEST(PeaksAtSteps, OneElementsTensionIsTheFramesToTheLastBit) {
  expectTheFramesTensions("scenes/paper.yaml", {});                             // rope with memory, point buoy
  expectTheFramesTensions("scenes/snap_chain.yaml", {"line.elements=20"});      // chain, prescribed top, bed
  expectTheFramesTensions("scenes/sinker_storm.yaml", {});                      // the last node a sinker
  expectTheFramesTensions("scenes/spar.yaml", {});                              // a spar's padeye at node 0
}

struct SnatchRun {
  SimulationResult result;
  double sampledMax_N = 0.0;
  double firstSample_s = 0.0;
};

SnatchRun runSnapChain(double outputInterval_s) {
  const SceneDef scene = loadScene("scenes/snap_chain.yaml", {"line.elements=20", "simulation.duration_s=12.5",
                                                             "simulation.analysis_start_s=7.5"});
  const Model model(scene.model);
  SimulationDef simulation = scene.simulation;
  simulation.output_dt_s = outputInterval_s;
  const StaticsResult statics = solveStatics(model);
  EXPECT_TRUE(statics.converged);
  SnatchRun run;
  run.firstSample_s = simulation.duration_s;
  run.sampledMax_N = 0.0;
  run.result = simulate(model, simulation, statics.state, outputGrid(simulation), [&](const Frame& frame) {
    if (frame.time_s >= simulation.analysis_start_s) {
      run.sampledMax_N = std::max(run.sampledMax_N, frame.topTension_N());
      run.firstSample_s = std::min(run.firstSample_s, frame.time_s);
    }
    return true;
  });
  EXPECT_EQ(run.result.status, RunStatus::Completed) << run.result.failure;
  return run;
}

// snap_chain at 20 elements over two periods, 7.5-12.5 s: sampled every 0.1 s, the snatches'
// peaks fall between the samples; sampled every 0.5 ms, they do not. The steps (the same in both
// runs: the integrator steps freely and interpolates the outputs) find the dense record's peak.
TEST(PeaksAtSteps, FindTheSnatchesPeakThatCoarseSamplesMiss) {
  const SnatchRun coarse = runSnapChain(0.1);
  const SnatchRun dense = runSnapChain(5e-4);
  const LoadPeaks& steps = coarse.result.topTensionAtSteps;
  ASSERT_GT(steps.steps, 1000);
  EXPECT_EQ(steps.steps, dense.result.topTensionAtSteps.steps);
  EXPECT_EQ(steps.max_N, dense.result.topTensionAtSteps.max_N);
  EXPECT_GE(steps.maxTime_s, 7.5);
  EXPECT_GE(steps.minTime_s, 7.5);
  EXPECT_EQ(steps.min_N, 0.0) << "the chain's top goes slack in every period";

  EXPECT_NEAR(steps.max_N, dense.sampledMax_N, 1e-3 * dense.sampledMax_N);
  EXPECT_LT(coarse.sampledMax_N, (1.0 - 0.01) * steps.max_N) << "the coarse samples should miss the peak";
}

}  // namespace
}  // namespace buoysim
