#include "app/render_external.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "app/output_folder.hpp"
#include "app/progress_bar.hpp"
#include "app/usage_error.hpp"
#include "analysis/run_analysis.hpp"
#include "app/video_painter.hpp"
#include "runs/moordyn_run.hpp"
#include "runs/nodes_csv_run.hpp"
#include "scene/scene_loader.hpp"

namespace buoysim::app {

namespace {

// The run and the scene it is drawn in, with the command line's overrides applied.
ExternalRun loadExternalRun(const SceneOptions& sceneOptions, const VideoOptions& videoOptions,
                            const ExternalRunOptions& external) {
  std::vector<std::string> overrides = sceneOptions.overrides;
  const std::vector<std::string> video = videoOptions.overrides();
  overrides.insert(overrides.end(), video.begin(), video.end());
  if (!external.moorDyn.empty()) {
    if (!sceneOptions.scenePath.empty())
      throw UsageError("--moordyn takes the scene from the MoorDyn input file; give no scene file");
    ExternalRun run = readMoorDynRun(external.moorDyn[0], external.moorDyn[1]);
    // The derived scene, overridden and validated as a scene file is.
    run.scene = finishBuiltScene(std::move(run.scene), external.moorDyn[0] + " (as a scene)", overrides);
    return run;
  }
  if (sceneOptions.scenePath.empty()) throw UsageError("--nodes needs the scene the run was made in");
  SceneDef scene = loadScene(sceneOptions.scenePath, overrides);
  return readNodesCsvRun(external.nodesFile, scene);
}

// The smallest 1, 2, 2.5 or 5 x 10^k at least value.
double niceCeiling(double value) {
  const double decade = std::pow(10.0, std::floor(std::log10(value)));
  for (const double factor : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (factor * decade >= value) return factor * decade;
  return 10.0 * decade;
}

}  // namespace

void addExternalRunOptions(CLI::App& command, ExternalRunOptions& options) {
  command.add_option("--nodes", options.nodesFile,
                     "Render this nodes.csv (an earlier run of the scene) instead of simulating");
  command.add_option("--moordyn", options.moorDyn,
                     "Render a MoorDyn v2 run: its input file and a line output file <base>_Line<ID>.out")
      ->expected(2)
      ->type_name("INPUT LINE.out");
}

int renderExternalRun(const SceneOptions& sceneOptions, const VideoOptions& videoOptions,
                      const ExternalRunOptions& external) {
  if (!external.nodesFile.empty() && !external.moorDyn.empty())
    throw UsageError("--nodes and --moordyn each give a run to render: give one");
  ExternalRun run = loadExternalRun(sceneOptions, videoOptions, external);
  SceneDef& scene = run.scene;
  const double first_s = run.frames.front().time_s, last_s = run.frames.back().time_s;
  const std::vector<double> all_s = videoFrameTimes(scene.video, last_s);
  std::vector<double> times_s;
  std::copy_if(all_s.begin(), all_s.end(), std::back_inserter(times_s), [&](double t) { return t >= first_s - 1e-9; });
  if (times_s.empty())
    throw UsageError(fmt::format("the video window (start {} s, duration {} s) holds no time of the run, "
                                 "which was recorded from {} s to {} s",
                                 scene.video.start_s, scene.video.duration_s, first_s, last_s));
  if (!(scene.video.tension_max_N > scene.video.tension_min_N)) {
    // The colour bar holds the whole recorded run (a simulation knows only its statics).
    double largest_N = 0.0;
    for (const Frame& frame : run.frames)
      for (const double tension_N : frame.elementTension_N) largest_N = std::max(largest_N, tension_N);
    scene.video.tension_min_N = 0.0;
    scene.video.tension_max_N = niceCeiling(std::max(1.05 * largest_N, 10.0));
  }
  const Model model(scene.model);
  const std::filesystem::path outputDir = outputDirFor(sceneOptions, scene);
  claimOutputDir(outputDir, sceneOptions.force);
  installInterruptHandlers();

  ReportPreview preview(mooringSiteOf(model));
  for (const double t_s : times_s) preview.add(frameAt(run.frames, t_s));
  RendererOptions rendererOptions;
  rendererOptions.shaderDirectory = videoOptions.shaderDir;
  rendererOptions.fairleadTop = run.top == TopKind::Fairlead;
  const Painter painter = makePainter(scene, model, run.frames.front(), std::move(preview), rendererOptions);
  const RecorderOutputs outputs = recorderOutputsFor(scene, outputDir);
  ProgressBar progress("render", static_cast<double>(times_s.size()), "frames/s");
  VideoRecorder recorder(*painter.painter, outputs, pollInterrupt, [&progress](int frames) { progress.update(frames); });
  fmt::print("rendering {} ({} frames recorded from {} s to {} s)\n", run.source, run.frames.size(), first_s, last_s);
  for (const double t_s : times_s)
    if (!recorder.addFrame(frameAt(run.frames, t_s))) break;
  const RecordingSummary summary = recorder.finish();
  progress.finish();
  printVideoSummary(scene, outputs, painter, summary);
  return kExitOk;
}

}  // namespace buoysim::app
