// The recorded run of every front end (simulate, run, figures, sweeps and fits on a pool;
// Python's simulate and sweep): from a RunStart, the integration with every frame of the
// output grid recorded (timeseries.csv, nodes.csv, summary.json; no file without an output
// folder) and the frames each consumer asks for delivered to it.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "core/simulation.hpp"
#include "analysis/statistics.hpp"
#include "study/run_control.hpp"
#include "study/run_duration.hpp"
#include "study/run_recorder.hpp"
#include "study/run_start.hpp"

namespace buoysim::study {

// Something fed a run's frames at its own times (merged with the output grid): a video, a
// run's analysis, a VTK export, Python's arrays. Its sink returning false stops the run.
struct FrameConsumer {
  std::vector<double> times_s;  // sorted
  FrameSink sink;
  // Top-level entries it adds to the run's summary.json (a video's colour scale); none: {}.
  nlohmann::json summaryEntries = nlohmann::json::object();
};

// A consumer of every frame of the scene's output grid.
FrameConsumer onOutputGrid(const SceneDef& scene, FrameSink sink);

struct RecordedRun {
  SimulationResult result;
  nlohmann::json summary;
  // Over the analysis window: what a sweep's table and a fit's objective read.
  RunningStatistics top_N;
  RunningStatistics anchor_N;
  RunningStatistics buoyDraft_m;
  TensionExtremes extremes;
  double maxUtilisation = 0.0;
};

// Runs and records as above (study/run_driver.hpp says how it ends). Each consumer gets
// its frames after the recorder, in the order given (a consumer's time within
// analysis/time_window's tolerance of an earlier one's, or of the grid's, gets that frame:
// mergedFrameTimes); control's stop is asked after each
// sample, its progress told the simulated time ("simulate", x real time). The windows
// --duration moved and the consumers' summaryEntries go into the summary. The run's wall
// time is the simulation's and the recorder's, without the time spent in the consumers
// (study/consumer_clock).
RecordedRun recordRun(const RunStart& start, const std::string& scenePath, const std::filesystem::path& outputDir,
                      std::span<const FrameConsumer> consumers, const RunControl& control,
                      std::span<const WindowAdjustment> adjustments = {});

}  // namespace buoysim::study
