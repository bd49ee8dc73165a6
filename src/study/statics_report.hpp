// The static equilibrium as a profile CSV and as lines on stdout.
#pragma once

#include <filesystem>
#include <string>

#include "core/model/model.hpp"
#include "core/statics/statics.hpp"
#include "scene/scene_def.hpp"

namespace buoysim::study {

// One row per node: arc length, position, and the tension/strain of the element below it
// (the anchor row repeats the last element's).
void writeStaticsProfile(const Model& model, const StaticsResult& statics, const std::filesystem::path& path);

// "1.23e-07 N", or "not finite" for a solve that diverged.
std::string residualText(double residual_N);

void printStatics(const SceneDef& scene, const Model& model, const StaticsResult& statics);

}  // namespace buoysim::study
