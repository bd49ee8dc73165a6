// `buoysim render SCENE`: statics, then the dynamics in memory, drawing the scene's video
// window into output/<scene>/<scene>.mp4 (and frames/ on request).
// `buoysim run SCENE`: the same, while also writing everything `simulate` writes.
#include <fmt/core.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "analysis/run_analysis.hpp"
#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "study/render_settings_from_scene.hpp"
#include "app/render_external.hpp"
#include "app/run_printout.hpp"
#include "app/scene_options.hpp"
#include "app/simulate_command.hpp"
#include "app/video_options.hpp"
#include "console/progress_bar.hpp"
#include "render/frame_renderer.hpp"
#include "render/video_recorder.hpp"
#include "study/output_folder.hpp"
#include "study/recorded_run.hpp"
#include "study/run_figures.hpp"
#include "study/run_start.hpp"
#include "study/usage_error.hpp"
#include "study/video_window.hpp"
#include "study/vtk_export.hpp"

namespace buoysim::app {

namespace {

// The shared body of `render` (record = false) and `run` (record = true).
int renderScene(const SceneOptions& sceneOptions, const VideoOptions& videoOptions, double duration_s, bool record,
                const VtkOptions& vtk) {
  const study::RunScene loaded = loadRunScene(sceneOptions, videoOptions.overrides(), duration_s, true);
  const SceneDef& scene = loaded.scene;
  const study::RunStart start(scene, record ? study::StaticsObserver(printStatics) : study::StaticsObserver());
  const std::vector<double> times_s = study::simulatedVideoTimes(scene);
  const std::filesystem::path outputDir = outputDirFor(sceneOptions, scene);
  study::claimOutputDir(outputDir, sceneOptions.force);

  installInterruptHandlers();
  RendererOptions rendererOptions;
  rendererOptions.shaderDirectory = videoOptions.shaderDir;
  const RecorderOutputs outputs = study::recorderOutputsFor(scene, outputDir);
  console::ProgressBar progress;
  const study::RunControl control = signalRunControl(&progress);
  if (!record) {
    const study::VideoResult video = study::renderSimulatedWindow(start, times_s, outputs, rendererOptions, control);
    if (video.run.status == RunStatus::Failed)
      fmt::print(stderr, "buoysim: simulation failed: {}\n", video.run.failure);
    printInMemorySimulation(video.run);
    printVideoSummary(scene, outputs, video.painter, video.recording);
    return exitCodeFor(video.run);
  }
  study::VideoOfRun video(start, times_s, outputs, rendererOptions, control);
  // `run` also feeds every sample of the output grid to the run's analysis, for its figures.
  RunAnalysis analysis = study::runAnalysisFor(scene, start.model);
  const std::unique_ptr<study::VtkExport> vtkExport = vtkExportFor(vtk, start, outputDir);
  std::vector<study::FrameConsumer> consumers;
  if (vtkExport) consumers.push_back(vtkConsumer(*vtkExport, scene));
  consumers.push_back(study::onOutputGrid(scene, std::ref(analysis)));
  consumers.push_back(video.consumer());
  const study::RecordedRun run =
      study::recordRun(start, sceneOptions.scenePath, outputDir, consumers, control, loaded.adjustments);
  printRunSummary(scene, run.summary, outputDir);
  if (vtkExport) fmt::print("wrote {} (ParaView)\n", vtkExport->finish().string());
  if (run.result.status == RunStatus::Completed && analysis.windowSampleCount() > 0)
    for (const std::filesystem::path& file :
         study::writeRunFigures(scene, start.model, analysis, outputDir / "figures"))
      fmt::print("wrote {}\n", file.string());
  const study::VideoResult recording = video.finish(run.result);
  printVideoSummary(scene, outputs, recording.painter, recording.recording);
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
    if (sceneOptions->scenePath.empty())
      throw study::UsageError("render needs a scene file (or --moordyn INPUT LINE.out)");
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
