// The static equilibrium as a profile CSV and as lines on stdout.
#pragma once

#include <filesystem>

#include "core/model.hpp"
#include "core/statics.hpp"
#include "scene/scene_def.hpp"

namespace buoysim::app {

// One row per node: arc length, position, and the tension/strain of the element below it
// (the anchor row repeats the last element's).
void writeStaticsProfile(const Model& model, const StaticsResult& statics, const std::filesystem::path& path);

void printStatics(const SceneDef& scene, const Model& model, const StaticsResult& statics);

}  // namespace buoysim::app
