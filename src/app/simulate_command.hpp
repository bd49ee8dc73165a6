// The dynamic run behind `simulate` (and `run`, which also renders): statics, then the
// integration with every output frame recorded, plus optional extra frames for a consumer.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "study/recorded_run.hpp"
#include "study/vtk_export.hpp"
#include "core/model/model.hpp"
#include "core/simulation.hpp"
#include "core/statics/statics.hpp"
#include "scene/scene_def.hpp"

namespace buoysim::app {

// The one-screen summary on stdout.
void printRunSummary(const SceneDef& scene, const nlohmann::json& summary, const std::filesystem::path& outputDir);

// --vtk [--vtk-every N] of `simulate` and `run`: the run as ParaView files into
// <output>/vtk/ (study/vtk_export), every N-th output time.
struct VtkOptions {
  bool write = false;
  int every = 1;
};
void addVtkOptions(CLI::App& command, VtkOptions& options);

// The exporter when asked for (else null), its surface patch fixed by the statics' frame.
std::unique_ptr<study::VtkExport> vtkExportFor(const VtkOptions& options, const Model& model,
                                               const SceneDef& scene, const Frame& statics,
                                               const std::filesystem::path& outputDir);

// Exit code for a finished run: 0, 1 (failed) or 130/143 (interrupted).
int exitCodeFor(const SimulationResult& result);

}  // namespace buoysim::app
