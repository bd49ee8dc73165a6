// `--duration S` of `simulate` and `run` on the command line; what it does to the scene's
// windows is study/run_duration.hpp's.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "app/scene_options.hpp"
#include "study/run_duration.hpp"

namespace buoysim::app {

// Registers --duration; duration_s stays 0 when it is not given.
void addDurationOption(CLI::App& command, double& duration_s);

// loadSceneForDuration with the options' and the extra overrides; prints
// "buoysim: note: <reason>" on stderr for each window moved. Throws SceneError on bad input.
RunScene loadRunScene(const SceneOptions& options, const std::vector<std::string>& extraOverrides, double duration_s,
                      bool rendersVideo);

}  // namespace buoysim::app
