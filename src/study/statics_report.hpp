// The outputs of `statics`: the static equilibrium as a profile CSV and as JSON (the command
// line prints it: app/run_printout).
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

// statics_profile.csv and statics.json (the scene, its file, the axes' convention and
// staticsJson) in outputDir.
void writeStaticsOutputs(const SceneDef& scene, const std::string& scenePath, const Model& model,
                         const StaticsResult& statics, const std::filesystem::path& outputDir);

// "1.23e-07 N", or "not finite" for a solve that diverged.
std::string residualText(double residual_N);

}  // namespace buoysim::study
