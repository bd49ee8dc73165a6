// `buoysim simulate SCENE`: statics, then the dynamic run, into output/<scene>/.
#include "app/simulate_command.hpp"

#include <fmt/core.h>

#include <memory>
#include <vector>

#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "app/run_printout.hpp"
#include "app/scene_options.hpp"
#include "console/progress_bar.hpp"
#include "study/output_folder.hpp"

namespace buoysim::app {

void addVtkOptions(CLI::App& command, VtkOptions& options) {
  command.add_flag("--vtk", options.write,
                   "Also write the run as ParaView files (VTK XML: line, buoy, water surface, .pvd) into <output>/vtk/");
  command.add_option("--vtk-every", options.every, "With --vtk: every N-th output time only (default 1: all)")
      ->check(CLI::PositiveNumber);
}

std::unique_ptr<study::VtkExport> vtkExportFor(const VtkOptions& options, const study::RunStart& start,
                                               const std::filesystem::path& outputDir) {
  if (!options.write) return nullptr;
  study::VtkExportSettings settings;
  settings.every = options.every;
  return std::make_unique<study::VtkExport>(start.model, start.scene.name, start.statics.frame, outputDir / "vtk",
                                            settings);
}

study::FrameConsumer vtkConsumer(study::VtkExport& vtkExport, const SceneDef& scene) {
  return study::onOutputGrid(scene, [&vtkExport](const Frame& frame) {
    vtkExport.add(frame);
    return true;
  });
}

int exitCodeFor(const SimulationResult& result) {
  switch (result.status) {
    // A signal during the last sample or frame: the outputs are whole, but the caller
    // (a shell loop, a job array) asked to stop and must see it.
    case RunStatus::Completed: return interruptRequested() ? interruptExitCode() : kExitOk;
    case RunStatus::Interrupted: return interruptRequested() ? interruptExitCode() : kExitInterrupted;
    case RunStatus::Failed: return kExitRuntimeFailure;
  }
  return kExitRuntimeFailure;
}

void addSimulateCommand(CLI::App& app, int& exitCode) {
  auto options = std::make_shared<SceneOptions>();
  auto duration_s = std::make_shared<double>(0.0);
  auto vtk = std::make_shared<VtkOptions>();
  CLI::App* command = app.add_subcommand("simulate", "Solve the statics, run the dynamics and write timeseries.csv, "
                                                     "nodes.csv and summary.json");
  addSceneOptions(*command, *options);
  addDurationOption(*command, *duration_s);
  addVtkOptions(*command, *vtk);
  command->callback([options, duration_s, vtk, &exitCode] {
    const study::RunScene run = loadRunScene(*options, {}, *duration_s, false);
    const SceneDef& scene = run.scene;
    const std::filesystem::path outputDir = outputDirFor(*options, scene);
    study::claimOutputDir(outputDir, options->force);
    const study::RunStart start(scene, printStatics);
    installInterruptHandlers();
    const std::unique_ptr<study::VtkExport> vtkExport = vtkExportFor(*vtk, start, outputDir);
    std::vector<study::FrameConsumer> consumers;
    if (vtkExport) consumers.push_back(vtkConsumer(*vtkExport, scene));
    console::ProgressBar progress;
    const study::RecordedRun recorded = study::recordRun(start, options->scenePath, outputDir, consumers,
                                                         signalRunControl(&progress), run.adjustments);
    printRunSummary(scene, recorded.summary, outputDir);
    if (vtkExport) fmt::print("wrote {} (ParaView)\n", vtkExport->finish().string());
    exitCode = exitCodeFor(recorded.result);
  });
}

}  // namespace buoysim::app
