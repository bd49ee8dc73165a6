// `--duration S` of `simulate` and `run` (and `duration=` in Python): the simulated time,
// from the command line. A user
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

#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "scene/scene_def.hpp"

namespace buoysim::study {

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

// Loads the scene with the overrides and, when duration_s > 0, that duration, moving the
// windows as above (the video window too when rendersVideo); each move is an adjustment
// (the front end tells the user). Throws SceneError on bad input.
RunScene loadSceneForDuration(const std::string& scenePath, const std::vector<std::string>& overrides,
                              double duration_s, bool rendersVideo);

// summary[summaryKey] = {from_s, to_s, reason} for each adjustment.
void addAdjustmentsTo(nlohmann::json& summary, std::span<const WindowAdjustment> adjustments);

}  // namespace buoysim::study
