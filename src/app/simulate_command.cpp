// `buoysim simulate SCENE`: statics, then the dynamic run, into output/<scene>/.
#include "simulate_command.hpp"

#include <algorithm>
#include <memory>
#include <exception>
#include <stdexcept>
#include <fmt/core.h>

#include "app/commands.hpp"
#include "study/interrupt.hpp"
#include "study/output_folder.hpp"
#include "study/run_recorder.hpp"
#include "app/scene_options.hpp"
#include "study/statics_gate.hpp"
#include "study/statics_report.hpp"
#include "study/vtk_export.hpp"

namespace buoysim::app {

using study::RecordedRun;
using study::RunScene;
using study::VtkExport;
using study::VtkExportSettings;
using study::claimOutputDir;
using study::installInterruptHandlers;
using study::interruptExitCode;
using study::interruptRequested;
using study::printStatics;
using study::requireStartableStatics;
using study::simulateAndRecord;

void printRunSummary(const SceneDef& scene, const nlohmann::json& summary, const std::filesystem::path& outputDir) {
  const auto& run = summary["run"];
  fmt::print("run '{}': {} at t = {:.2f} s, {} steps ({} rejected), {:.2f} s wall, {:.0f}x real time ({})\n",
             scene.name, run["status"].get<std::string>(), run["end_time_s"].get<double>(),
             run["accepted_steps"].get<long>(), run["rejected_steps"].get<long>(), run["wall_time_s"].get<double>(),
             run["real_time_factor"].get<double>(), run["integrator"].get<std::string>());
  // Why a run stopped goes to stderr too, where pipelines and logs look for it.
  const std::string status = run["status"].get<std::string>();
  if (status == toString(RunStatus::Failed))
    fmt::print(stderr, "buoysim: error: the run failed: {}\n", run["failure"].get<std::string>());
  if (status == toString(RunStatus::Interrupted))
    fmt::print(stderr, "buoysim: interrupted at t = {:.2f} s; the outputs so far are complete and the summary says "
               "'interrupted'\n", run["end_time_s"].get<double>());
  const auto& window = summary["analysis_window_s"];
  const auto& top = summary["top_tension"];
  if (top["samples"].get<long>() > 0) {
    fmt::print("  top tension over t = {:.0f}-{:.0f} s ({} samples):\n", window[0].get<double>(),
               window[1].get<double>(), top["samples"].get<long>());
    fmt::print("              mean        max        min        std\n");
    fmt::print("    N   {:10.1f} {:10.1f} {:10.1f} {:10.2f}\n", top["mean_N"].get<double>(), top["max_N"].get<double>(),
               top["min_N"].get<double>(), top["std_N"].get<double>());
    fmt::print("    lbf {:10.1f} {:10.1f} {:10.1f} {:10.2f}\n", top["mean_lbf"].get<double>(),
               top["max_lbf"].get<double>(), top["min_lbf"].get<double>(), top["std_lbf"].get<double>());
    if (const auto& fairlead = summary["fairlead_force"]; fairlead.is_object()) {
      const auto& size = fairlead["magnitude"];
      fmt::print("  fairlead load |F| N {:6.1f} {:10.1f} {:10.1f} {:10.2f}\n", size["mean_N"].get<double>(),
                 size["max_N"].get<double>(), size["min_N"].get<double>(), size["std_N"].get<double>());
    }
  } else {
    fmt::print("  no samples in the analysis window (t >= {:.0f} s)\n", window[0].get<double>());
  }
  const bool anyBreakingStrength = std::any_of(scene.model.line.segments.begin(), scene.model.line.segments.end(),
                                               [](const SegmentDef& s) { return s.law == TensionLaw::Synthetic; });
  if (anyBreakingStrength)
    fmt::print("  max utilisation T/B_s = {:.3f}\n", summary["max_utilisation"].get<double>());
  else  // chain and wire segments carry EA, not a breaking strength: no utilisation to give
    fmt::print("  max utilisation T/B_s: none (no segment has a breaking strength)\n");
  for (const auto& warning : summary["warnings"]) fmt::print("  WARNING: {}\n", warning.get<std::string>());
  fmt::print("wrote {}/timeseries.csv, nodes.csv, summary.json\n", outputDir.string());
}

void addVtkOptions(CLI::App& command, VtkOptions& options) {
  command.add_flag("--vtk", options.write,
                   "Also write the run as ParaView files (VTK XML: line, buoy, water surface, .pvd) into <output>/vtk/");
  command.add_option("--vtk-every", options.every, "With --vtk: every N-th output time only (default 1: all)")
      ->check(CLI::PositiveNumber);
}

std::unique_ptr<VtkExport> vtkExportFor(const VtkOptions& options, const Model& model, const SceneDef& scene,
                                        const Frame& statics, const std::filesystem::path& outputDir) {
  if (!options.write) return nullptr;
  VtkExportSettings settings;
  settings.every = options.every;
  return std::make_unique<VtkExport>(model, scene.name, statics, outputDir / "vtk", settings);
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
    const RunScene run = loadRunScene(*options, {}, *duration_s, false);
    const SceneDef& scene = run.scene;
    const std::filesystem::path outputDir = outputDirFor(*options, scene);
    claimOutputDir(outputDir, options->force);
    const Model model(scene.model);
    const StaticsResult statics = solveStatics(model);
    printStatics(scene, model, statics);
    requireStartableStatics(model, statics);
    installInterruptHandlers();
    const std::unique_ptr<VtkExport> vtkExport = vtkExportFor(*vtk, model, scene, statics.frame, outputDir);
    const std::vector<double> vtkTimes_s = vtkExport ? outputGrid(scene.simulation) : std::vector<double>{};
    const RecordedRun recorded = simulateAndRecord(
        scene, options->scenePath, model, statics, outputDir, vtkTimes_s,
        vtkExport ? FrameSink([&vtkExport](const Frame& frame) {
                      vtkExport->add(frame);
                      return true;
                    }) : FrameSink{},
        run.adjustments);
    printRunSummary(scene, recorded.summary, outputDir);
    if (vtkExport) fmt::print("wrote {} (ParaView)\n", vtkExport->finish().string());
    exitCode = exitCodeFor(recorded.result);
  });
}

}  // namespace buoysim::app
