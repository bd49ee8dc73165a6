// The scenes a fit runs: a case's scene with the parameters at given values (and the keys
// that scale with them), and the values written into a scene file.
#pragma once

#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/model/model_validation.hpp"
#include "study/fit/fit_file.hpp"
#include "scene/scene_def.hpp"

namespace buoysim::study {

// Every scene value that the parameters set: each parameter's key with its value, then each
// scaled key with scene value x (parameter / its scene value)^power.
std::vector<std::pair<std::string, double>> parameterAssignments(const FitDef& fit, std::span<const double> values);

// The case's scene with stageSet (e.g. a shorter run of the global stage) and then the
// parameters applied. Throws std::runtime_error when that scene is not valid.
SceneDef caseSceneAt(const FitDef& fit, const FitCase& fitCase, std::span<const double> values,
                     std::span<const FitOverride> stageSet);

// What is wrong with that scene; empty when it is valid.
std::vector<DefIssue> caseSceneIssues(const FitDef& fit, const FitCase& fitCase, std::span<const double> values,
                                      std::span<const FitOverride> stageSet);

}  // namespace buoysim::study
