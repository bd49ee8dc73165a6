// The rope's colour scale in a video, and where it came from: the scene's
// (video.tension_min_N, video.tension_max_N) when it gives one, else from 0 to the round
// number at or above the largest element tension of the frames the video shows
// (TensionScale::covering), which the preview pass over the video window finds before the
// first frame is drawn — for a window simulated in memory and for a recorded run's frames
// alike. So the bar holds every tension drawn, and the rope saturates at its top only where a
// scene asks for a narrower bar. `render` and `run` print it; `run` writes it into
// summary.json ("video_colour_scale").
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "render/colormap.hpp"

namespace buoysim::study {

struct VideoColourScale {
  TensionScale range;
  bool fromScene = false;         // the scene's tension_min_N / tension_max_N
  double largestTension_N = 0.0;  // of any element in any frame of the video
};

// The scene's scale when it gives one (renderSettingsFor's tensionScale), else
// TensionScale::covering(largestTension_N).
VideoColourScale videoColourScale(const std::optional<TensionScale>& sceneScale, double largestTension_N);

// {min_N, max_N, from: "scene" | "video window", window_max_tension_N}.
nlohmann::json videoColourScaleJson(const VideoColourScale& scale);

}  // namespace buoysim::study
