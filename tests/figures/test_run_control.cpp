// The one stop/progress/failure protocol of study's runs (study/run_control, run_driver,
// recorded_run, parallel_runs): a stop callback asked once per sample, a progress sink told
// each task, and a consumer's exception handled alike in a run alone and on the pool; a
// run's wall time without its consumers'.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/scene_loader.hpp"
#include "study/parallel_runs.hpp"
#include "study/recorded_run.hpp"
#include "study/run_start.hpp"

namespace buoysim::study {
namespace {

SceneDef shortScene(const std::string& elements = "10") {
  return loadScene("scenes/paper.yaml",
                   {"simulation.duration_s=2", "simulation.analysis_start_s=0", "line.elements=" + elements});
}

// What a sink was told, in order.
struct SinkLog : ProgressSink {
  std::vector<std::string> events;
  double lastDone = -1.0;
  void begin(const std::string& label, double total, const std::string& rateUnit) override {
    events.push_back("begin " + label + " " + std::to_string(static_cast<int>(total)) + " " + rateUnit);
  }
  void advance(double done) override { lastDone = done; }
  void end(bool completed) override { events.push_back(completed ? "end completed" : "end stopped"); }
};

TEST(RunControl, TheStopIsAskedOncePerSampleAndStopsTheRunInterrupted) {
  const SceneDef scene = shortScene();
  const RunStart start(scene);
  int asked = 0;
  SinkLog progress;
  const RecordedRun run =
      recordRun(start, "scenes/paper.yaml", {}, {}, RunControl([&asked] { return ++asked == 5; }, {}, &progress));
  EXPECT_EQ(run.result.status, RunStatus::Interrupted);
  EXPECT_EQ(asked, 5);
  EXPECT_NEAR(run.result.endTime_s, 0.4, 1e-12);  // samples at 0, 0.1, ..., 0.4
  EXPECT_EQ(run.summary["top_tension"]["samples"], 5);
  EXPECT_EQ(progress.events, (std::vector<std::string>{"begin simulate 2 x real time", "end completed"}));
  EXPECT_NEAR(progress.lastDone, 0.4, 1e-12);
}

TEST(RunControl, AConsumersExceptionStopsTheRunAndReachesTheCaller) {
  const SceneDef scene = shortScene();
  const RunStart start(scene);
  const std::vector<FrameConsumer> failing{onOutputGrid(scene, [](const Frame& frame) -> bool {
    if (frame.time_s > 0.25) throw std::runtime_error("cannot write the frame");
    return true;
  })};
  SinkLog progress;
  EXPECT_THROW(recordRun(start, "scenes/paper.yaml", {}, failing, RunControl({}, {}, &progress)), std::runtime_error);
  EXPECT_EQ(progress.events, (std::vector<std::string>{"begin simulate 2 x real time", "end stopped"}));
}

// A run's wall time is the simulation's own (and its recorder's): what its consumers take
// beside it, as a video's drawing and encoding does, is not counted (study/consumer_clock).
// A consumer that holds every sample 2 ms: the run's wall time and the consumer's together
// fit in the wall time of the whole call. Counted in, the consumer's 40 ms would be there
// twice and pass the call's time, whatever the machine's speed.
TEST(RunControl, TheRunsWallTimeLeavesOutItsConsumers) {
  using Clock = std::chrono::steady_clock;
  const SceneDef scene = shortScene();
  const RunStart start(scene);
  double consumer_s = 0.0;
  const std::vector<FrameConsumer> slow{onOutputGrid(scene, [&consumer_s](const Frame&) {
    const auto begin = Clock::now();
    while (Clock::now() - begin < std::chrono::milliseconds(2)) {
    }
    consumer_s += std::chrono::duration<double>(Clock::now() - begin).count();
    return true;
  })};
  const auto begin = Clock::now();
  const RecordedRun run = recordRun(start, "scenes/paper.yaml", {}, slow, {});
  const double call_s = std::chrono::duration<double>(Clock::now() - begin).count();
  ASSERT_EQ(run.result.status, RunStatus::Completed);
  EXPECT_GE(consumer_s, 0.021 * 2 - 1e-9) << "21 samples";
  EXPECT_GT(run.result.wallTime_s, 0.0);
  EXPECT_LE(run.result.wallTime_s + consumer_s, call_s);
  EXPECT_EQ(run.summary["run"]["wall_time_s"], run.result.wallTime_s);
  EXPECT_EQ(run.summary["run"]["real_time_factor"], 2.0 / run.result.wallTime_s);
}

// On the pool a job that throws (here its statics, refused by the gate) fails with the
// reason, and the others go on.
TEST(RunControl, AJobThatThrowsFailsWithItsReasonAndTheOthersComplete) {
  const SceneDef scene = shortScene();
  const SceneDef refused = loadScene("scenes/paper.yaml", {"current.speed_m_s=50"});
  const std::vector<RunJob> jobs{{&refused, "scenes/paper.yaml", {}, false}, {&scene, "scenes/paper.yaml", {}, false}};
  const std::vector<RunOutcome> outcomes = runInParallel(jobs, 1, {});
  EXPECT_EQ(outcomes[0].status, RunStatus::Failed);
  EXPECT_NE(outcomes[0].failure.find("no equilibrium within the rope's strength"), std::string::npos)
      << outcomes[0].failure;
  EXPECT_EQ(outcomes[1].status, RunStatus::Completed) << outcomes[1].failure;
}

TEST(RunControl, ThePoolStopsAtTheCallbackAndStartsNoRunAfterIt) {
  const SceneDef scene = shortScene();
  const std::vector<RunJob> jobs(3, RunJob{&scene, "scenes/paper.yaml", {}, false});
  std::atomic<int> samples{0};
  SinkLog progress;
  const std::vector<RunOutcome> outcomes =
      runInParallel(jobs, 1, RunControl([&samples] { return ++samples >= 3; }, {}, &progress), "three runs");
  EXPECT_EQ(outcomes[0].status, RunStatus::Interrupted);
  for (std::size_t j = 1; j < outcomes.size(); ++j) {
    EXPECT_EQ(outcomes[j].status, RunStatus::Interrupted);
    EXPECT_EQ(outcomes[j].failure, "interrupted before it started");
  }
  EXPECT_EQ(progress.events, (std::vector<std::string>{"begin three runs 3 runs/s", "end completed"}));
  EXPECT_EQ(progress.lastDone, 3.0);
}

TEST(RunStart, ARefusedStaticsThrowsAfterTheObserverSawIt) {
  const SceneDef scene = loadScene("scenes/paper.yaml", {"current.speed_m_s=50"});
  bool observed = false;
  EXPECT_THROW(RunStart(scene, [&observed](const SceneDef&, const Model&, const StaticsResult&) { observed = true; }),
               std::runtime_error);
  EXPECT_TRUE(observed);
}

}  // namespace
}  // namespace buoysim::study
