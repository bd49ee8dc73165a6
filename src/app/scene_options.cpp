#include "scene_options.hpp"

#include <fmt/core.h>

#include <cstdio>

#include "scene/scene_loader.hpp"

namespace buoysim::app {

using study::RunScene;
using study::WindowAdjustment;
using study::loadSceneForDuration;

void addSceneOptions(CLI::App& command, SceneOptions& options, SceneArgument scene) {
  CLI::Option* path = command.add_option("scene", options.scenePath, "Scene file (YAML), e.g. scenes/paper.yaml");
  if (scene == SceneArgument::Required) path->required();
  command.add_option("-o,--output", options.outputDir, "Output folder (default: output/<scene name>)");
  command.add_option("--set", options.overrides,
                     "Override a scene parameter by its key path, e.g. --set waves.height_m=2 (repeatable)");
  addForceOption(command, options.force);
}

void addForceOption(CLI::App& command, bool& force) {
  command.add_flag("--force", force,
                   "Write into an output folder that already holds a run's outputs, replacing them");
}

SceneDef loadSceneWith(const SceneOptions& options, const std::vector<std::string>& extraOverrides,
                       const SceneAdjustment& adjust) {
  std::vector<std::string> overrides = options.overrides;
  overrides.insert(overrides.end(), extraOverrides.begin(), extraOverrides.end());
  return loadScene(options.scenePath, overrides, adjust);
}

std::filesystem::path outputDirFor(const SceneOptions& options, const SceneDef& scene) {
  if (!options.outputDir.empty()) return options.outputDir;
  return std::filesystem::path("output") / scene.name;
}

void addDurationOption(CLI::App& command, double& duration_s) {
  command
      .add_option("--duration", duration_s,
                  "Simulated seconds (overrides simulation.duration_s; an analysis start or video start from the "
                  "scene file past it moves inside the run)")
      ->check(CLI::PositiveNumber);
}

RunScene loadRunScene(const SceneOptions& options, const std::vector<std::string>& extraOverrides, double duration_s,
                      bool rendersVideo) {
  std::vector<std::string> overrides = options.overrides;
  overrides.insert(overrides.end(), extraOverrides.begin(), extraOverrides.end());
  RunScene run = loadSceneForDuration(options.scenePath, overrides, duration_s, rendersVideo);
  // Only for a scene that loaded: a refused one ran nothing that a note could explain.
  for (const WindowAdjustment& adjustment : run.adjustments)
    fmt::print(stderr, "buoysim: note: {}\n", adjustment.reason);
  return run;
}

}  // namespace buoysim::app
