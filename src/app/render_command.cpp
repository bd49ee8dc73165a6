// `buoysim render SCENE`: statics, then the dynamics in memory, drawing the scene's video
// window into output/<scene>/<scene>.mp4 (and frames/ on request).
// `buoysim run SCENE`: the same, while also writing everything `simulate` writes.
#include <fmt/core.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "study/interrupt.hpp"
#include "study/output_folder.hpp"
#include "study/progress_bar.hpp"
#include "study/render_settings_from_scene.hpp"
#include "app/render_external.hpp"
#include "study/usage_error.hpp"
#include "study/run_figures.hpp"
#include "app/scene_options.hpp"
#include "app/simulate_command.hpp"
#include "study/statics_gate.hpp"
#include "study/statics_report.hpp"
#include "app/video_options.hpp"
#include "study/video_painter.hpp"
#include "study/video_window.hpp"
#include "study/vtk_export.hpp"
#include "core/model.hpp"
#include "analysis/time_cursor.hpp"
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
int renderScene(const SceneOptions& sceneOptions, const VideoOptions& videoOptions, double duration_s, bool record,
                const VtkOptions& vtk) {
  const RunScene loaded = loadRunScene(sceneOptions, videoOptions.overrides(), duration_s, true);
  const SceneDef& scene = loaded.scene;
  const Model model(scene.model);
  const StaticsResult statics = solveStatics(model);
  if (record) printStatics(scene, model, statics);
  requireStartableStatics(model, statics);
  const std::vector<double> times_s = simulatedVideoTimes(scene);
  const std::filesystem::path outputDir = outputDirFor(sceneOptions, scene);
  claimOutputDir(outputDir, sceneOptions.force);

  installInterruptHandlers();
  RendererOptions rendererOptions;
  rendererOptions.shaderDirectory = videoOptions.shaderDir;
  const RecorderOutputs outputs = study::recorderOutputsFor(scene, outputDir);
  if (!record) {
    // One poll per frame; the preview pass only asks.
    ProgressBar progress("render", static_cast<double>(times_s.size()), "frames/s");
    const VideoResult video =
        renderSimulatedWindow(scene, model, statics, times_s, outputs, rendererOptions, interruptRequested,
                              pollInterrupt, [&progress](int frames) { progress.update(frames); });
    if (video.run.status == RunStatus::Failed) fmt::print(stderr, "buoysim: simulation failed: {}\n", video.run.failure);
    progress.finish();
    printVideoSummary(scene, outputs, video.painter, video.recording);
    return exitCodeFor(video.run);
  }
  const Painter painter = makePainter(
      scene, model, statics.frame,
      previewReport(model, scene.simulation, statics.state, times_s, [] { return !interruptRequested(); }),
      rendererOptions);
  // `run` shows the simulation's progress bar, whose recorder of the outputs polls once per sample.
  VideoRecorder recorder(*painter.painter, outputs, interruptRequested);
  const FrameSink drawFrame = [&recorder](const Frame& frame) { return recorder.addFrame(frame); };

  // `run` also feeds every sample of the output grid to the run's analysis, for its figures.
  RunAnalysis analysis(analysisWindowFor(scene.simulation, scene.model.waves), mooringSiteOf(model));
  const std::vector<double> grid_s = outputGrid(scene.simulation);
  const std::vector<double> allTimes_s = mergedFrameTimes(grid_s, times_s);
  const std::unique_ptr<VtkExport> vtkExport = vtkExportFor(vtk, model, scene, statics.frame, outputDir);
  const FrameSink analyse = [&analysis, &vtkExport](const Frame& frame) {
    if (vtkExport) vtkExport->add(frame);
    return analysis(frame);
  };
  const FrameSink sinks = [analyseOnGrid = atTimes(grid_s, analyse), drawOnFrames = atTimes(times_s, drawFrame)](
                              const Frame& frame) { return analyseOnGrid(frame) && drawOnFrames(frame); };
  const RecordedRun run =
      simulateAndRecord(scene, sceneOptions.scenePath, model, statics, outputDir, allTimes_s, sinks, loaded.adjustments);
  printRunSummary(scene, run.summary, outputDir);
  if (vtkExport) fmt::print("wrote {} (ParaView)\n", vtkExport->finish().string());
  if (run.result.status == RunStatus::Completed && analysis.windowSampleCount() > 0)
    for (const std::filesystem::path& file : writeRunFigures(scene, model, analysis, outputDir / "figures"))
      fmt::print("wrote {}\n", file.string());
  const RecordingSummary summary = recorder.finish();
  printVideoSummary(scene, outputs, painter, summary);
  return exitCodeFor(run.result);
}

void addSceneRenderCommand(CLI::App& app, int& exitCode, const char* name, const char* help, bool record) {
  auto sceneOptions = std::make_shared<SceneOptions>();
  auto videoOptions = std::make_shared<VideoOptions>();
  auto duration_s = std::make_shared<double>(0.0);
  auto vtk = std::make_shared<VtkOptions>();
  auto external = std::make_shared<ExternalRunOptions>();
  CLI::App* command = app.add_subcommand(name, help);
  // `render --moordyn` takes its scene from the MoorDyn input.
  addSceneOptions(*command, *sceneOptions, record ? SceneArgument::Required : SceneArgument::Optional);
  addVideoOptions(*command, *videoOptions);
  if (record) addDurationOption(*command, *duration_s);
  if (record) addVtkOptions(*command, *vtk);
  if (!record) addExternalRunOptions(*command, *external);
  command->callback([sceneOptions, videoOptions, duration_s, vtk, external, record, &exitCode] {
    if (external->given()) {
      exitCode = renderExternalRun(*sceneOptions, *videoOptions, *external);
      return;
    }
    if (sceneOptions->scenePath.empty()) throw UsageError("render needs a scene file (or --moordyn INPUT LINE.out)");
    exitCode = renderScene(*sceneOptions, *videoOptions, *duration_s, record, *vtk);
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
