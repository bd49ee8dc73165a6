// `buoysim render SCENE`: statics, then the dynamics in memory, drawing the scene's video
// window into output/<scene>/<scene>.mp4 (and frames/ on request).
// `buoysim run SCENE`: the same, while also writing everything `simulate` writes.
#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/duration_option.hpp"
#include "app/interrupt.hpp"
#include "app/output_folder.hpp"
#include "app/progress_bar.hpp"
#include "app/render_external.hpp"
#include "app/usage_error.hpp"
#include "app/run_figures.hpp"
#include "app/scene_options.hpp"
#include "app/simulate_command.hpp"
#include "app/statics_gate.hpp"
#include "app/statics_report.hpp"
#include "app/video_options.hpp"
#include "app/video_painter.hpp"
#include "core/model.hpp"
#include "core/simulation.hpp"
#include "core/statics.hpp"
#include "io/atomic_file.hpp"
#include "render/frame_renderer.hpp"
#include "render/video_recorder.hpp"
#include "report/report_compositor.hpp"
#include "report/report_preview.hpp"

namespace buoysim::app {

namespace {

// The shared body of `render` (record = false) and `run` (record = true).
int renderScene(const SceneOptions& sceneOptions, const VideoOptions& videoOptions, double duration_s, bool record) {
  const RunScene loaded = loadRunScene(sceneOptions, videoOptions.overrides(), duration_s, true);
  const SceneDef& scene = loaded.scene;
  const Model model(scene.model);
  const StaticsResult statics = solveStatics(model);
  if (record) printStatics(scene, model, statics);
  requireStartableStatics(model, statics);
  const std::vector<double> times_s = videoFrameTimes(scene.video, scene.simulation.duration_s);
  if (times_s.empty()) {
    fmt::print(stderr, "buoysim: error: the video window (start {} s, duration {} s) holds no frame of the {} s run\n",
               scene.video.start_s, scene.video.duration_s, scene.simulation.duration_s);
    return kExitBadInput;
  }
  const std::filesystem::path outputDir = outputDirFor(sceneOptions, scene);
  claimOutputDir(outputDir, sceneOptions.force);

  installInterruptHandlers();
  RendererOptions rendererOptions;
  rendererOptions.shaderDirectory = videoOptions.shaderDir;
  const Painter painter = makePainter(
      scene, model, statics.frame,
      previewReport(model, scene.simulation, statics.state, times_s, [] { return !interruptRequested(); }),
      rendererOptions);
  const RecorderOutputs outputs = recorderOutputsFor(scene, outputDir);

  // `run` shows the simulation's progress bar; `render` its own, in frames.
  std::unique_ptr<ProgressBar> progress;
  if (!record) progress = std::make_unique<ProgressBar>("render", static_cast<double>(times_s.size()), "frames/s");
  // One poll per frame: `run`'s recorder of the outputs already polls once per sample.
  const std::function<bool()> stopRequested = record ? std::function<bool()>(interruptRequested) : pollInterrupt;
  VideoRecorder recorder(*painter.painter, outputs, stopRequested, [&progress](int frames) {
    if (progress) progress->update(frames);
  });
  const FrameSink drawFrame = [&recorder](const Frame& frame) { return recorder.addFrame(frame); };

  SimulationResult result;
  if (record) {
    // `run` also feeds every sample of the output grid to the run's analysis, for its figures.
    RunAnalysis analysis(analysisWindowFor(scene.simulation, scene.model.waves), mooringSiteOf(model));
    const std::vector<double> grid_s = outputGrid(scene.simulation);
    std::vector<double> allTimes_s;
    std::merge(grid_s.begin(), grid_s.end(), times_s.begin(), times_s.end(), std::back_inserter(allTimes_s));
    allTimes_s.erase(std::unique(allTimes_s.begin(), allTimes_s.end()), allTimes_s.end());
    const FrameSink analyse = [&analysis](const Frame& frame) { return analysis(frame); };
    const FrameSink sinks = [analyseOnGrid = atTimes(grid_s, analyse), drawOnFrames = atTimes(times_s, drawFrame)](
                                const Frame& frame) { return analyseOnGrid(frame) && drawOnFrames(frame); };
    const RecordedRun run =
        simulateAndRecord(scene, sceneOptions.scenePath, model, statics, outputDir, allTimes_s, sinks, loaded.adjustments);
    result = run.result;
    printRunSummary(scene, run.summary, outputDir);
    if (result.status == RunStatus::Completed && analysis.windowSampleCount() > 0)
      for (const std::filesystem::path& file : writeRunFigures(scene, model, analysis, outputDir / "figures"))
        fmt::print("wrote {}\n", file.string());
  } else {
    result = simulateThroughLastOutput(model, scene.simulation, statics.state, times_s, drawFrame);
    if (result.status == RunStatus::Failed) fmt::print(stderr, "buoysim: simulation failed: {}\n", result.failure);
  }
  const RecordingSummary summary = recorder.finish();
  if (progress) progress->finish();
  printVideoSummary(scene, outputs, painter, summary);
  return exitCodeFor(result);
}

void addSceneRenderCommand(CLI::App& app, int& exitCode, const char* name, const char* help, bool record) {
  auto sceneOptions = std::make_shared<SceneOptions>();
  auto videoOptions = std::make_shared<VideoOptions>();
  auto duration_s = std::make_shared<double>(0.0);
  auto external = std::make_shared<ExternalRunOptions>();
  CLI::App* command = app.add_subcommand(name, help);
  // `render --moordyn` takes its scene from the MoorDyn input.
  addSceneOptions(*command, *sceneOptions, record ? SceneArgument::Required : SceneArgument::Optional);
  addVideoOptions(*command, *videoOptions);
  if (record) addDurationOption(*command, *duration_s);
  if (!record) addExternalRunOptions(*command, *external);
  command->callback([sceneOptions, videoOptions, duration_s, external, record, &exitCode] {
    if (external->given()) {
      exitCode = renderExternalRun(*sceneOptions, *videoOptions, *external);
      return;
    }
    if (sceneOptions->scenePath.empty()) throw UsageError("render needs a scene file (or --moordyn INPUT LINE.out)");
    exitCode = renderScene(*sceneOptions, *videoOptions, *duration_s, record);
  });
}

}  // namespace

void addRenderCommands(CLI::App& app, int& exitCode) {
  addSceneRenderCommand(app, exitCode, "render",
                        "Simulate in memory and render the scene's video window to <name>.mp4 (and PNG frames); "
                        "or render a recorded run: --nodes nodes.csv SCENE, --moordyn INPUT LINE.out",
                        false);
  addSceneRenderCommand(app, exitCode, "run",
                        "Simulate, write what `simulate` writes, and render the video window", true);
}

}  // namespace buoysim::app
