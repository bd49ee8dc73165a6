#include "app/duration_option.hpp"

#include <fmt/core.h>

#include <cstdio>

namespace buoysim::app {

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
