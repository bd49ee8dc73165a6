#include "app/render_external.hpp"

#include <fmt/core.h>

#include <memory>

#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "app/run_printout.hpp"
#include "console/progress_bar.hpp"
#include "study/render_settings_from_scene.hpp"
#include "runs/moordyn_run.hpp"
#include "runs/nodes_csv_run.hpp"
#include "scene/scene_loader.hpp"
#include "study/output_folder.hpp"
#include "study/usage_error.hpp"
#include "study/video_window.hpp"

namespace buoysim::app {

using study::UsageError;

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
  const std::vector<double> times_s = study::recordedVideoTimes(scene.video, run.frames);
  const Model model(scene.model);
  const std::filesystem::path outputDir = outputDirFor(sceneOptions, scene);
  study::claimOutputDir(outputDir, sceneOptions.force);
  installInterruptHandlers();

  RendererOptions rendererOptions;
  rendererOptions.shaderDirectory = videoOptions.shaderDir;
  rendererOptions.fairleadTop = run.top == TopKind::Fairlead;
  const RecorderOutputs outputs = study::recorderOutputsFor(scene, outputDir);
  fmt::print("rendering {} ({} frames recorded from {} s to {} s)\n", run.source, run.frames.size(),
             run.frames.front().time_s, run.frames.back().time_s);
  console::ProgressBar progress;
  const study::VideoResult video = study::renderRecordedFrames(scene, model, run.frames, times_s, outputs,
                                                               rendererOptions, signalRunControl(&progress));
  printVideoSummary(scene, outputs, video.painter, video.recording);
  return kExitOk;
}

}  // namespace buoysim::app
