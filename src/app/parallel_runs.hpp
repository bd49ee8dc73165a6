// Many independent runs on a pool of std::threads, one run per thread at a time, with a
// progress bar over runs. Each run solves its statics, simulates and records its outputs
// (timeseries.csv, nodes.csv, summary.json) into its own folder, and keeps a RunAnalysis
// for figures. Results come back in the order of the jobs, whatever the thread timing.
// Safe because the Model is const and simulate() keeps all mutable state per call.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "analysis/run_analysis.hpp"
#include "core/simulation.hpp"
#include "core/statistics.hpp"
#include "scene/scene_def.hpp"

namespace buoysim::app {

struct RunJob {
  const SceneDef* scene = nullptr;      // outlives the pool
  std::string scenePath;                // for the summary
  std::filesystem::path outputDir;
};

struct RunOutcome {
  RunStatus status = RunStatus::Failed;
  std::string failure;                  // why it failed (statics, divergence, an exception)
  RunningStatistics top_N;              // over the analysis window
  RunningStatistics anchor_N;
  double maxUtilisation = 0.0;          // largest T / B_s of any element at any sample
  double wallTime_s = 0.0;
  std::shared_ptr<const RunAnalysis> analysis;  // null if the run could not start
};

// threads = 0: all cores. Polls the interrupt flag; runs not started after an interrupt
// are reported Interrupted.
std::vector<RunOutcome> runInParallel(const std::vector<RunJob>& jobs, unsigned threads,
                                      const std::string& progressLabel);

unsigned defaultThreadCount();

}  // namespace buoysim::app
