#include "study/video_colour_scale.hpp"

namespace buoysim::study {

VideoColourScale videoColourScale(const std::optional<TensionScale>& sceneScale, double largestTension_N) {
  return {sceneScale.value_or(TensionScale::covering(largestTension_N)), sceneScale.has_value(), largestTension_N};
}

nlohmann::json videoColourScaleJson(const VideoColourScale& scale) {
  return {{"min_N", scale.range.min_N},
          {"max_N", scale.range.max_N},
          {"from", scale.fromScene ? "scene" : "video window"},
          {"window_max_tension_N", scale.largestTension_N}};
}

}  // namespace buoysim::study
