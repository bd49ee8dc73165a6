// Many independent runs on a pool of std::threads, one run per thread at a time, with their
// progress counted in runs. Each run is a recorded run (study/recorded_run.hpp) into its own
// folder and, when its job asks, keeps a RunAnalysis for figures. Results come back in the
// order of the jobs, whatever the thread timing.
// Runs are started costliest first (by estimatedRunCost), so that the last run to finish is
// a short one and the threads finish together (longest-processing-time-first scheduling).
// Safe because the Model is const and simulate() keeps all mutable state per call.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "analysis/run_analysis.hpp"
#include "core/model/model.hpp"
#include "core/simulation.hpp"
#include "analysis/statistics.hpp"
#include "scene/scene_def.hpp"
#include "study/run_control.hpp"

namespace buoysim::study {

struct RunOutcome;

struct RunJob {
  const SceneDef* scene = nullptr;      // outlives the pool
  std::string scenePath;                // for the summary
  std::filesystem::path outputDir;      // empty: write no file, keep the statistics only
  // Keep the run's RunAnalysis in its outcome, for figures: whole-run traces, three doubles
  // per sample (150-300 kB for 600 s at 0.1 s). Off for sweeps, whose memory must not grow
  // with the run count.
  bool keepAnalysis = false;
  // Also fed every frame of the output grid, after the recorder: a sink made for the run's
  // model once its statics pass (the assessment's record of the run, study/assessment/). It
  // may write only state of its own job's.
  std::function<FrameSink(const Model& model)> frameSink = nullptr;
  // Called on the run's thread as soon as the run ends, whatever its status, before the next
  // starts: an assessment keeps each finished run in its cache at once (resumable after a
  // Ctrl-C or a kill). It may write only state of its own job's; what it throws marks the run failed.
  std::function<void(const RunOutcome& outcome)> finished = nullptr;
};

struct RunOutcome {
  RunStatus status = RunStatus::Failed;
  std::string failure;                  // why it failed (statics, divergence, an exception)
  RunningStatistics top_N;              // over the analysis window
  RunningStatistics anchor_N;
  double zeroUpcrossingPeriod_s = 0.0;  // T_z of the top tension (0 below two up-crossings)
  double mostProbableMaximum_N = 0.0;   // its Rayleigh MPM for analysis.storm_duration_s
  RunningStatistics buoyDraft_m;        // over the analysis window
  double maxUtilisation = 0.0;          // largest T / B_s of any element at any sample
  double wallTime_s = 0.0;
  std::shared_ptr<const RunAnalysis> analysis;  // null unless the job kept it and the run started
};

// threads = 0: all cores. control's stopAfterStep is asked by every thread once per sample
// (it must be thread-safe); runs not started after a stop (stopAsked) are reported
// Interrupted. A run that throws (its statics refused, a file that cannot be written) is
// reported Failed with the reason, and the others go on. Progress: progressLabel, the runs
// finished of jobs.size(), in runs/s.
std::vector<RunOutcome> runInParallel(const std::vector<RunJob>& jobs, unsigned threads, const RunControl& control,
                                      const std::string& progressLabel = "runs");

unsigned defaultThreadCount();

// A relative estimate of a run's wall time, for the start order only: duration x
// elements^1.4 x (1 + H^2 / 2 m^2). The exponent is the measured growth of bdf2's cost
// with the element count; the wave term fits the paper's system, where 3 m waves cost
// 4-5x what 0.5 m waves do (steps follow the buoy's accelerations).
double estimatedRunCost(const SceneDef& scene);

// The order in which to start jobs: by estimatedRunCost, costliest first; ties keep the
// jobs' order.
std::vector<std::size_t> startOrder(const std::vector<RunJob>& jobs);

}  // namespace buoysim::study
