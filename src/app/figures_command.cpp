// `buoysim figures SCENE [-o DIR] [--set ...]`: runs the scene and writes its figures into
// <output>/figures/. `buoysim figures --paper [-o DIR]`: the paper's figures and tables.
#include <fmt/core.h>

#include <chrono>
#include <functional>
#include <memory>
#include <vector>

#include "analysis/run_analysis.hpp"
#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "study/paper/paper_figures.hpp"
#include "app/run_printout.hpp"
#include "app/scene_options.hpp"
#include "app/simulate_command.hpp"
#include "console/progress_bar.hpp"
#include "scene/scene_loader.hpp"
#include "study/output_folder.hpp"
#include "study/recorded_run.hpp"
#include "study/run_figures.hpp"
#include "study/run_start.hpp"

namespace buoysim::app {

namespace {

struct FiguresOptions {
  SceneOptions scene;
  bool paper = false;
  std::string scenesDir = "scenes";
  unsigned threads = 0;
};

void printWritten(const std::vector<std::filesystem::path>& files) {
  for (const std::filesystem::path& file : files) fmt::print("wrote {}\n", file.string());
}

int sceneFigures(const SceneOptions& options) {
  const study::RunScene run = loadRunScene(options, {}, 0.0, false);
  const SceneDef& scene = run.scene;
  const study::RunStart start(scene, printStatics);
  const std::filesystem::path outputDir = outputDirFor(options, scene);
  study::claimOutputDir(outputDir, options.force);
  installInterruptHandlers();
  // Every frame of the output grid feeds the analysis as well as the recorder.
  RunAnalysis analysis = study::runAnalysisFor(scene, start.model);
  const std::vector<study::FrameConsumer> consumers{study::onOutputGrid(scene, std::ref(analysis))};
  console::ProgressBar progress;
  const study::RecordedRun recorded =
      study::recordRun(start, options.scenePath, outputDir, consumers, signalRunControl(&progress));
  printRunSummary(scene, recorded.summary, outputDir);
  if (recorded.result.status != RunStatus::Completed) return exitCodeFor(recorded.result);
  study::requireFigureSamples(scene, analysis);
  printWritten(study::writeRunFigures(scene, start.model, analysis, outputDir / "figures"));
  return kExitOk;
}

int paperFigures(const FiguresOptions& options) {
  study::PaperFiguresOptions paper;
  paper.scenesDir = options.scenesDir;
  paper.scenePath = options.scene.scenePath;
  // Another system's figures go beside the paper's own, not over them.
  const std::string folder =
      paper.scenePath.empty() ? "paper_figures" : "paper_figures_" + loadScene(paper.scenePath, options.scene.overrides).name;
  paper.outputDir = options.scene.outputDir.empty() ? std::filesystem::path("output") / folder
                                                    : std::filesystem::path(options.scene.outputDir);
  paper.threads = options.threads;
  study::claimOutputDir(paper.outputDir, options.scene.force);
  paper.overrides = options.scene.overrides;
  installInterruptHandlers();
  console::ProgressBar progress;
  paper.control = {interruptRequested, {}, &progress};
  const auto start = std::chrono::steady_clock::now();
  const study::PaperFiguresResult result = study::writePaperFigures(paper);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  printWritten(result.images);
  printWritten(result.tables);
  fmt::print("figures --paper: {} runs ({} failed) in {:.1f} s wall\n", result.runCount, result.failedRuns, wall_s);
  if (interruptRequested()) return interruptExitCode();
  return result.failedRuns == 0 ? kExitOk : kExitRuntimeFailure;
}

}  // namespace
void addFiguresCommand(CLI::App& app, int& exitCode) {
  auto options = std::make_shared<FiguresOptions>();
  CLI::App* command = app.add_subcommand("figures", "Run a scene and write its figures (profile, tension "
                                                    "profile, time series, range graph, watch circle, plan), or "
                                                    "with --paper the paper's Fig. 6-8 and Tables 1-2");
  command->add_option("scene", options->scene.scenePath,
                      "Scene file (YAML), e.g. scenes/paper.yaml; with --paper, the system to draw the paper's "
                      "figures for (default: the paper's scenes), e.g. scenes/paper_identified.yaml");
  command->add_option("-o,--output", options->scene.outputDir,
                      "Output folder (default: output/<scene name>, or output/paper_figures)");
  command->add_option("--set", options->scene.overrides,
                      "Override a scene parameter by its key path (repeatable; with --paper, of every scene)");
  addForceOption(*command, options->scene.force);
  command->add_flag("--paper", options->paper, "Regenerate the paper's figures and tables in one command");
  command->add_option("--scenes", options->scenesDir, "With --paper: the folder of the paper's sweep files and "
                                                      "scenes (default: scenes)");
  command->add_option("--threads", options->threads, "With --paper: runs at once (default: all cores)")
      ->check(CLI::PositiveNumber);
  command->callback([options, &exitCode] {
    if (!options->paper && options->scene.scenePath.empty())
      throw CLI::ValidationError("figures", "give a scene file or --paper (with a scene file: that system's paper figures)");
    exitCode = options->paper ? paperFigures(*options) : sceneFigures(options->scene);
  });
}

}  // namespace buoysim::app
