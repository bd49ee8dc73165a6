// The dynamic run behind `simulate` (and `run`, which also renders): statics, then the
// integration with every output frame recorded, plus optional extra frames for a consumer.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "app/duration_option.hpp"
#include "core/model.hpp"
#include "core/simulation.hpp"
#include "core/statics.hpp"
#include "scene/scene_def.hpp"

namespace buoysim::app {

struct RecordedRun {
  SimulationResult result;
  nlohmann::json summary;
};

// Simulates from the static equilibrium, writing timeseries.csv, nodes.csv and summary.json
// into outputDir. extraTimes_s (sorted) are delivered to extraSink as well, merged in time
// order with the output grid (a time on both goes to both). The windows --duration moved go
// into the summary. Polls the interrupt flag.
RecordedRun simulateAndRecord(const SceneDef& scene, const std::string& scenePath, const Model& model,
                              const StaticsResult& statics, const std::filesystem::path& outputDir,
                              std::span<const double> extraTimes_s = {}, const FrameSink& extraSink = {},
                              std::span<const WindowAdjustment> adjustments = {});

// The one-screen summary on stdout.
void printRunSummary(const SceneDef& scene, const nlohmann::json& summary, const std::filesystem::path& outputDir);

// Exit code for a finished run: 0, 1 (failed) or 130/143 (interrupted).
int exitCodeFor(const SimulationResult& result);

}  // namespace buoysim::app
