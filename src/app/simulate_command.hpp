// What `simulate` shares with `run` and `figures`: the VTK export's options and the exit
// code of a finished run.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>

#include "core/simulation.hpp"
#include "study/recorded_run.hpp"
#include "study/run_start.hpp"
#include "study/vtk_export.hpp"

namespace buoysim::app {

// --vtk [--vtk-every N] of `simulate` and `run`: the run as ParaView files into
// <output>/vtk/ (study/vtk_export), every N-th output time.
struct VtkOptions {
  bool write = false;
  int every = 1;
};
void addVtkOptions(CLI::App& command, VtkOptions& options);

// The exporter when asked for (else null), its surface patch fixed by the statics' frame.
std::unique_ptr<study::VtkExport> vtkExportFor(const VtkOptions& options, const study::RunStart& start,
                                               const std::filesystem::path& outputDir);

// The exporter as a consumer of every output time of the run.
study::FrameConsumer vtkConsumer(study::VtkExport& vtkExport, const SceneDef& scene);

// Exit code for a finished run: 0, 1 (failed) or 130/143 (interrupted).
int exitCodeFor(const SimulationResult& result);

}  // namespace buoysim::app
