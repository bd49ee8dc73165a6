// Options every scene command shares: the scene file, --set overrides and the output folder.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene_def.hpp"
#include "scene/scene_loader.hpp"
#include "study/run_duration.hpp"

namespace buoysim::app {

struct SceneOptions {
  std::string scenePath;
  std::vector<std::string> overrides;  // --set key.path=value
  std::string outputDir;               // -o; default output/<scene name>
  bool force = false;                  // --force: replace the outputs of an earlier run
};

enum class SceneArgument { Required, Optional };

// The scene, --set, -o and --force. An Optional scene is the command's to check.
void addSceneOptions(CLI::App& command, SceneOptions& options, SceneArgument scene = SceneArgument::Required);

// --force alone, for commands with options of their own (figures, sweep); pass the flag
// to study::claimOutputDir (study/output_folder.hpp).
void addForceOption(CLI::App& command, bool& force);

// Loads and validates the scene with the overrides, any extra ones (e.g. the video options)
// and the adjustment; throws SceneError on bad input.
SceneDef loadSceneWith(const SceneOptions& options, const std::vector<std::string>& extraOverrides = {},
                       const SceneAdjustment& adjust = {});

std::filesystem::path outputDirFor(const SceneOptions& options, const SceneDef& scene);

// `--duration S` of `simulate` and `run`; what it does to the scene's windows is
// study/run_duration.hpp's. Registers --duration; duration_s stays 0 when it is not given.
void addDurationOption(CLI::App& command, double& duration_s);

// loadSceneForDuration with the options' and the extra overrides; prints
// "buoysim: note: <reason>" on stderr for each window moved. Throws SceneError on bad input.
study::RunScene loadRunScene(const SceneOptions& options, const std::vector<std::string>& extraOverrides,
                             double duration_s, bool rendersVideo);

}  // namespace buoysim::app
