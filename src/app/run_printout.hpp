// What `statics`, `simulate`, `run`, `render` and `figures` print about a run on stdout
// (and why a run stopped on stderr, where pipelines and logs look for it).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/model/model.hpp"
#include "core/simulation.hpp"
#include "core/statics/statics.hpp"
#include "render/video_recorder.hpp"
#include "scene/scene_def.hpp"
#include "study/video_painter.hpp"

namespace buoysim::app {

// The static equilibrium: convergence, top and anchor tension, whether the bed holds a
// sinker, the buoy's offset or the fairlead's load.
void printStatics(const SceneDef& scene, const Model& model, const StaticsResult& statics);

// The one-screen summary of a recorded run (its summary.json), with a sinker's drag and
// largest displacement.
void printRunSummary(const SceneDef& scene, const nlohmann::json& summary, const std::filesystem::path& outputDir);

// The simulation `render` runs in memory for its video: how far, and its own wall time and
// real-time factor (without the drawing).
void printInMemorySimulation(const SimulationResult& run);

// The frames drawn, their size, the speed of drawing and encoding, the colour bar, and the
// files written.
void printVideoSummary(const SceneDef& scene, const RecorderOutputs& outputs, const study::Painter& painter,
                       const RecordingSummary& summary);

}  // namespace buoysim::app
