// Consistency of a whole scene: the model and the run (validateModelDef and
// validateSimulationDef), plus what only the scene has: its name, the video and the camera.
#pragma once

#include <vector>

#include "core/model/model_validation.hpp"
#include "scene/scene_def.hpp"

namespace buoysim {

std::vector<DefIssue> validateSceneDef(const SceneDef& scene);

}  // namespace buoysim
