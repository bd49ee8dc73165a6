// `--duration S` of `simulate` and `run`: the simulated time, from the command line. A user
// who shortens a run there for a quick look expects it to run, so a window the scene file
// (or a default) places past the new end moves inside it, with a note on stderr and an
// entry in summary.json:
// - simulation.analysis_start_s moves to the end of the wave ramp, or to 0 when the ramp
//   lasts the whole run (or there are no waves);
// - video.start_s (commands that render) moves so that the video ends with the run: its
//   last video.duration_s seconds, or all of it.
// A window placed on the command line (--set, --video-start, --whole) is never moved: with
// it, as with a duration from the file or from --set simulation.duration_s, an
// inconsistent pair stays an error.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "app/scene_options.hpp"
#include "scene/scene_def.hpp"

namespace buoysim::app {

// One window moved because of --duration.
struct WindowAdjustment {
  std::string keyPath;     // "simulation.analysis_start_s" or "video.start_s"
  std::string summaryKey;  // its entry in summary.json: "analysis_start_adjusted", "video_start_adjusted"
  double from_s = 0.0;
  double to_s = 0.0;
  std::string reason;      // one line: the duration, the old value and where it was written, the new one
};

struct RunScene {
  SceneDef scene;
  std::vector<WindowAdjustment> adjustments;
};

// Registers --duration; duration_s stays 0 when it is not given.
void addDurationOption(CLI::App& command, double& duration_s);

// Loads the scene with the options' and the extra overrides and, when duration_s > 0, that
// duration, moving the windows as above (the video window too when rendersVideo); prints
// "buoysim: note: <reason>" on stderr for each window moved. Throws SceneError on bad input.
RunScene loadRunScene(const SceneOptions& options, const std::vector<std::string>& extraOverrides, double duration_s,
                      bool rendersVideo);

// summary[summaryKey] = {from_s, to_s, reason} for each adjustment.
void addAdjustmentsTo(nlohmann::json& summary, std::span<const WindowAdjustment> adjustments);

}  // namespace buoysim::app
