// Running sweeps: parallel runs give the serial numbers, shards merge into the unsharded
// table byte for byte, and the core is safe to run in several threads at once.
#include <gtest/gtest.h>

#include <thread>

#include "study/sweep_runner.hpp"
#include "core/model/model.hpp"
#include "core/statics/statics.hpp"
#include "scene/scene_loader.hpp"
#include "sweep_fixture.hpp"

namespace buoysim::study {
namespace {

using test::readText;
using test::scratchDir;
using test::writeSweepFile;

// Four short runs: enough for two shards of two and for threads to interleave.
SweepDef smallSweep(const std::filesystem::path& dir) {
  return loadSweep(writeSweepFile(dir, "set:\n  simulation.duration_s: 30\n  simulation.analysis_start_s: 10\n"
                                       "  line.elements: 10\nvary:\n  current.speed_m_s: [0.3, 0.8]\n"
                                       "  waves.height_m: [0.5, 1.5]\n")
                       .string());
}

TEST(SweepRuns, ParallelRunsGiveTheSerialNumbers) {
  const auto dir = scratchDir("parallel");
  const SweepDef sweep = smallSweep(dir);
  const SweepResult serial = runSweep(sweep, dir / "serial", Shard{}, 1, {});
  const SweepResult parallel = runSweep(sweep, dir / "parallel", Shard{}, 2, {});
  for (const RunOutcome& outcome : parallel.outcomes) ASSERT_EQ(outcome.status, RunStatus::Completed) << outcome.failure;
  const std::string table = readText(serial.table);
  EXPECT_EQ(table, readText(parallel.table));
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 2 + 4);  // header, units, four runs
  for (const SweepRun& run : sweep.runs)
    EXPECT_EQ(readText(dir / "serial" / "runs" / run.id / "timeseries.csv"),
              readText(dir / "parallel" / "runs" / run.id / "timeseries.csv"))
        << run.id;
}

TEST(SweepRuns, MergedShardsEqualTheUnshardedSweepByteForByte) {
  const auto dir = scratchDir("shards");
  const SweepDef sweep = smallSweep(dir);
  const SweepResult whole = runSweep(sweep, dir / "whole", Shard{}, 2, {});
  const SweepResult first = runSweep(sweep, dir / "shard1", parseShard("1/2"), 1, {});
  const SweepResult second = runSweep(sweep, dir / "shard2", parseShard("2/2"), 1, {});
  ASSERT_EQ(first.runs.size(), 2u);
  EXPECT_EQ(first.runs[1]->index, 2u);  // index = i - 1 (mod N)
  EXPECT_EQ(second.runs[0]->index, 1u);
  const auto merged = mergeSweepShards({dir / "shard2", dir / "shard1"}, dir / "merged");
  EXPECT_EQ(readText(merged), readText(whole.table));
  EXPECT_TRUE(std::filesystem::exists(dir / "merged" / "runs" / "run_003" / "timeseries.csv"));
  EXPECT_THROW(mergeSweepShards({dir / "shard1"}, dir / "incomplete"), std::runtime_error);
  EXPECT_THROW(mergeSweepShards({dir / "shard1", dir / "shard1"}, dir / "twice"), std::runtime_error);
}

TEST(SweepRuns, ShardSyntax) {
  EXPECT_EQ(parseShard("3/8").index, 2u);
  EXPECT_EQ(parseShard("3/8").count, 8u);
  for (const char* bad : {"0/2", "3/2", "1", "a/2", "1/0", "1/2x"}) EXPECT_THROW(parseShard(bad), std::invalid_argument) << bad;
}

// Costliest first, so that two threads finish together: the 1.5 m wave runs (indices 1 and
// 3 of smallSweep's grid) start before the 0.5 m ones, and equal estimates keep their order.
TEST(SweepRuns, RunsStartCostliestFirst) {
  const auto dir = scratchDir("order");
  const SweepDef sweep = smallSweep(dir);
  std::vector<RunJob> jobs;
  for (const SweepRun& run : sweep.runs) jobs.push_back({&run.scene, sweep.scenePath, dir / run.id});
  EXPECT_EQ(startOrder(jobs), (std::vector<std::size_t>{1, 3, 0, 2}));
  SceneDef longer = sweep.runs[0].scene;
  longer.simulation.duration_s *= 10.0;
  EXPECT_GT(estimatedRunCost(longer), estimatedRunCost(sweep.runs[3].scene));
  longer = sweep.runs[0].scene;
  longer.model.line.elements *= 2;
  EXPECT_GT(estimatedRunCost(longer), estimatedRunCost(sweep.runs[0].scene));
}

// The claim the thread pool rests on: one const Model, simulated in two threads at once,
// gives exactly the frames of a serial run.
TEST(CoreThreadSafety, ConcurrentRunsOfOneModelMatchASerialRun) {
  const SceneDef scene = loadScene("scenes/paper.yaml", {"simulation.duration_s=20", "simulation.analysis_start_s=5", "line.elements=12"});
  const Model model(scene.model);
  const StaticsResult statics = solveStatics(model);
  const std::vector<double> times_s = outputGrid(scene.simulation);
  const auto runOnce = [&](std::vector<Frame>& frames) {
    simulate(model, scene.simulation, statics.state, times_s, [&frames](const Frame& frame) {
      frames.push_back(frame);
      return true;
    });
  };
  std::vector<Frame> serial;
  runOnce(serial);
  std::vector<Frame> a, b;
  std::thread first([&] { runOnce(a); });
  std::thread second([&] { runOnce(b); });
  first.join();
  second.join();
  ASSERT_EQ(serial.size(), times_s.size());
  for (const std::vector<Frame>* frames : {&a, &b}) {
    ASSERT_EQ(frames->size(), serial.size());
    for (std::size_t k = 0; k < serial.size(); ++k) {
      EXPECT_EQ((*frames)[k].nodeX_m, serial[k].nodeX_m) << "frame " << k;
      EXPECT_EQ((*frames)[k].elementTension_N, serial[k].elementTension_N) << "frame " << k;
    }
  }
}

}  // namespace
}  // namespace buoysim::study
