// The dynamic run behind `simulate`, `run`, `figures` and Python's buoysim.simulate: from the
// statics, the integration with every output frame recorded, plus optional extra frames for
// a consumer.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "core/model.hpp"
#include "core/simulation.hpp"
#include "core/statics.hpp"
#include "scene/scene_def.hpp"
#include "study/run_duration.hpp"

namespace buoysim::app {

struct RecordedRun {
  SimulationResult result;
  nlohmann::json summary;
};

// Simulates from the static equilibrium, writing timeseries.csv, nodes.csv and summary.json
// into outputDir. extraTimes_s (sorted) are delivered to extraSink as well, merged in time
// order with the output grid (a time on both, to analysis/time_window's tolerance, goes to
// both as the grid's frame: mergedFrameTimes). The windows --duration moved go
// into the summary. Polls the interrupt flag; extraSink returning false stops the run too
// (Interrupted). A progress bar on stderr when it is a terminal and showProgress.
RecordedRun simulateAndRecord(const SceneDef& scene, const std::string& scenePath, const Model& model,
                              const StaticsResult& statics, const std::filesystem::path& outputDir,
                              std::span<const double> extraTimes_s = {}, const FrameSink& extraSink = {},
                              std::span<const WindowAdjustment> adjustments = {}, bool showProgress = true);

}  // namespace buoysim::app
