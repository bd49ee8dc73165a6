#include "study/fit/fit_scenes.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "scene/read_log.hpp"
#include "scene/scene_overrides.hpp"
#include "scene/scene_validation.hpp"

namespace buoysim::study {

namespace {

// Applies the stage's overrides and the parameters; what goes wrong goes to log or issues.
SceneDef buildScene(const FitDef& fit, const FitCase& fitCase, std::span<const double> values,
                    std::span<const FitOverride> stageSet, std::vector<DefIssue>& issues) {
  SceneDef scene = fitCase.scene;
  ReadLog log;
  for (const FitOverride& entry : stageSet)
    applyOverrideNode(entry.keyPath, entry.keyMark, entry.value, fit.path, scene, log);
  for (const auto& [keyPath, value] : parameterAssignments(fit, values))
    applyOverride(fmt::format("{}={:.17g}", keyPath, value), scene, log);
  for (const Diagnostic& diagnostic : log.sortedDiagnostics()) issues.push_back({"", diagnostic.message, {}});
  if (issues.empty()) issues = validateSceneDef(scene);
  return scene;
}

}  // namespace

std::vector<std::pair<std::string, double>> parameterAssignments(const FitDef& fit, std::span<const double> values) {
  std::vector<std::pair<std::string, double>> assignments;
  for (std::size_t p = 0; p < fit.parameters.size(); ++p) {
    const FitParameter& parameter = fit.parameters[p];
    assignments.emplace_back(parameter.keyPath, values[p]);
    for (const FitScaling& scaling : parameter.scales)
      assignments.emplace_back(scaling.keyPath,
                               scaling.sceneValue * std::pow(values[p] / parameter.sceneValue, scaling.power));
  }
  return assignments;
}

SceneDef caseSceneAt(const FitDef& fit, const FitCase& fitCase, std::span<const double> values,
                     std::span<const FitOverride> stageSet) {
  std::vector<DefIssue> issues;
  SceneDef scene = buildScene(fit, fitCase, values, stageSet, issues);
  if (!issues.empty())
    throw std::runtime_error(fmt::format("case '{}': not a valid scene at these parameter values: {}: {}", fitCase.name,
                                         issues.front().keyPath, issues.front().message));
  return scene;
}

std::vector<DefIssue> caseSceneIssues(const FitDef& fit, const FitCase& fitCase, std::span<const double> values,
                                      std::span<const FitOverride> stageSet) {
  std::vector<DefIssue> issues;
  buildScene(fit, fitCase, values, stageSet, issues);
  return issues;
}

}  // namespace buoysim::study
