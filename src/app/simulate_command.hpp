// The dynamic run behind `simulate` (and `run`, which also renders): statics, then the
// integration with every output frame recorded, plus optional extra frames for a consumer.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "study/recorded_run.hpp"
#include "core/model.hpp"
#include "core/simulation.hpp"
#include "core/statics.hpp"
#include "scene/scene_def.hpp"

namespace buoysim::app {

// The one-screen summary on stdout.
void printRunSummary(const SceneDef& scene, const nlohmann::json& summary, const std::filesystem::path& outputDir);

// --vtk of `simulate` and `run`: the run as ParaView files into <output>/vtk/ (study/vtk_export).
void addVtkOption(CLI::App& command, bool& vtk);

// Exit code for a finished run: 0, 1 (failed) or 130/143 (interrupted).
int exitCodeFor(const SimulationResult& result);

}  // namespace buoysim::app
