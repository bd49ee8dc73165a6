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
#include "app/run_figures.hpp"
#include "app/scene_options.hpp"
#include "app/simulate_command.hpp"
#include "app/statics_gate.hpp"
#include "app/statics_report.hpp"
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

// Command-line shortcuts for the scene's video:/camera: keys; each becomes a --set
// override, so it is validated exactly like the file.
struct VideoOptions {
  double start_s = -1.0;
  double duration_s = 0.0;
  double fps = 0.0;
  int width = 0;
  int height = 0;
  int msaa = -1;
  bool png = false;
  bool noMp4 = false;
  bool whole = false;
  std::string camera;
  std::string layout;
  std::string shaderDir;

  std::vector<std::string> overrides() const {
    std::vector<std::string> result;
    if (whole) result.insert(result.end(), {"video.start_s=0", "video.duration_s=-1"});
    if (start_s >= 0.0) result.push_back(fmt::format("video.start_s={}", start_s));
    if (duration_s != 0.0) result.push_back(fmt::format("video.duration_s={}", duration_s));
    if (fps > 0.0) result.push_back(fmt::format("video.fps={}", fps));
    if (width > 0) result.push_back(fmt::format("video.width={}", width));
    if (height > 0) result.push_back(fmt::format("video.height={}", height));
    if (msaa >= 0) result.push_back(fmt::format("video.msaa={}", msaa));
    if (png) result.push_back("video.png=true");
    if (noMp4) result.push_back("video.mp4=false");
    if (!camera.empty()) result.push_back("camera.preset=" + camera);
    if (!layout.empty()) result.push_back("video.layout=" + layout);
    return result;
  }
};

void addVideoOptions(CLI::App& command, VideoOptions& options) {
  command.add_option("--video-start", options.start_s, "First frame's simulated time, s (video.start_s)");
  command.add_option("--video-duration", options.duration_s, "Video length, simulated s; -1 = to the end");
  command.add_flag("--whole", options.whole, "Render the whole simulation (from t = 0 to the end)");
  command.add_option("--fps", options.fps, "Frames per simulated second (video.fps)");
  command.add_option("--width", options.width, "Picture width, pixels (made even)");
  command.add_option("--height", options.height, "Picture height, pixels (made even)");
  command.add_option("--msaa", options.msaa, "Anti-aliasing samples: 0 = off, up to 4");
  command.add_flag("--png", options.png, "Also write the PNG sequence frames/frame_000001.png ...");
  command.add_flag("--no-mp4", options.noMp4, "Do not write the MP4");
  command.add_option("--camera", options.camera, "Camera preset: perspective, side, top (plan view, north up) or follow");
  command.add_option("--layout", options.layout,
                     "Frame layout: plain (the 3-D view) or report (live profile and tension panels beside it)");
  command.add_option("--shader-dir", options.shaderDir, "GLSL directory (default: $BUOYSIM_SHADER_DIR or the built-in)");
}

// What draws the frames: the 3-D view alone, or (video.layout: report) the compositor with
// its panels. Both after the preview pass, which tells the camera where the buoy goes and
// the plan view its watch circle, and fixes the report panels' trace and axes.
struct Painter {
  std::unique_ptr<FramePainter> painter;
  const FrameRenderer* view = nullptr;  // the 3-D part, for the summary
};

Painter makePainter(const SceneDef& scene, const Model& model, const StaticsResult& statics,
                    const std::vector<double>& times_s, RendererOptions options) {
  const std::string title = scene.video.title.empty() ? scene.name : scene.video.title;
  ReportPreview preview =
      previewReport(model, scene.simulation, statics.state, times_s, [] { return !interruptRequested(); });
  options.buoyExtremes_m = preview.buoyExtremes_m();
  options.watchCircle = preview.watchCircle();
  Painter result;
  if (scene.video.layout == VideoLayout::Report) {
    auto compositor = std::make_unique<ReportCompositor>(model, scene.video, scene.camera, title, statics.frame,
                                                         std::move(preview), options);
    result.view = &compositor->view();
    result.painter = std::move(compositor);
  } else {
    auto renderer = std::make_unique<FrameRenderer>(model, scene.video, scene.camera, title, statics.frame, options);
    result.view = renderer.get();
    result.painter = std::move(renderer);
  }
  return result;
}

void printVideoSummary(const SceneDef& scene, const RecorderOutputs& outputs, const Painter& painter,
                       const RecordingSummary& summary) {
  const std::string layout =
      scene.video.layout == VideoLayout::Report
          ? fmt::format(", report layout: 3-D view {}x{} + panels", painter.view->width(), painter.view->height())
          : std::string();
  fmt::print("rendered {} frames ({}x{}{}, {}x MSAA, {:g} fps = {:.1f} s of video): {:.1f} s drawing and encoding "
             "({:.1f} frames/s), {:.1f} s wall with the simulation\n",
             summary.frames, painter.painter->width(), painter.painter->height(), layout, painter.view->samples(),
             scene.video.fps, summary.frames / scene.video.fps, summary.renderTime_s, summary.framesPerSecond(),
             summary.wallTime_s);
  if (summary.interrupted) fmt::print("  interrupted: the video stops early but is complete and playable\n");
  if (!outputs.mp4.empty()) fmt::print("wrote {}\n", outputs.mp4.string());
  if (!outputs.pngDirectory.empty()) fmt::print("wrote {}/frame_*.png\n", outputs.pngDirectory.string());
}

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
  const Painter painter = makePainter(scene, model, statics, times_s, rendererOptions);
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
  CLI::App* command = app.add_subcommand(name, help);
  addSceneOptions(*command, *sceneOptions);
  addVideoOptions(*command, *videoOptions);
  if (record) addDurationOption(*command, *duration_s);
  command->callback([sceneOptions, videoOptions, duration_s, record, &exitCode] {
    exitCode = renderScene(*sceneOptions, *videoOptions, *duration_s, record);
  });
}

}  // namespace

void addRenderCommands(CLI::App& app, int& exitCode) {
  addSceneRenderCommand(app, exitCode, "render",
                        "Simulate in memory and render the scene's video window to <name>.mp4 (and PNG frames)", false);
  addSceneRenderCommand(app, exitCode, "run",
                        "Simulate, write what `simulate` writes, and render the video window", true);
}

}  // namespace buoysim::app
