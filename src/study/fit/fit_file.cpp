#include "study/fit/fit_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <span>
#include <sstream>
#include <string_view>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "study/fit/fit_reader.hpp"
#include "study/fit/fit_scenes.hpp"
#include "study/fit/fitted_scene.hpp"
#include "analysis/statistics.hpp"
#include "scene/key_path.hpp"
#include "scene/read_log.hpp"
#include "scene/scalar_parse.hpp"
#include "scene/scene_loader.hpp"
#include "scene/scene_overrides.hpp"
#include "scene/scene_validation.hpp"
#include "scene/suggest.hpp"
#include "scene/tree_reader.hpp"
#include "scene/yaml_documents.hpp"

namespace buoysim::study {

namespace {

constexpr std::array<std::string_view, 10> kTopKeys = {"name",  "description", "scene",       "fitted_name", "set",
                                                       "parameters", "cases", "constraints", "search",   "sensitivity"};
constexpr std::array<std::string_view, 5> kParameterKeys = {"key", "bounds", "log", "start", "scales"};
constexpr std::array<std::string_view, 3> kCaseKeys = {"name", "set", "targets"};
constexpr std::array<std::string_view, 6> kTargetKeys = {"output", "statistic", "value", "unit", "weight", "uncertainty"};
constexpr std::array<std::string_view, 6> kConstraintKeys = {"case",    "output",   "statistic",
                                                             "at_most", "at_least", "unit"};
constexpr std::array<std::string_view, 3> kSearchKeys = {"global", "local", "seed"};
constexpr std::array<std::string_view, 5> kGlobalKeys = {"algorithm", "evaluations", "population", "set",
                                                         "constraint_penalty"};
constexpr std::array<std::string_view, 4> kLocalKeys = {"algorithm", "evaluations", "relative_tolerance",
                                                        "initial_step"};
constexpr std::array<std::string_view, 1> kSensitivityKeys = {"relative_step"};

constexpr std::array<std::string_view, 4> kOutputWords = {"top_tension", "anchor_tension", "buoy_draft_fraction",
                                                          "utilisation"};
constexpr std::array<std::string_view, 4> kStatisticWords = {"mean", "max", "min", "std"};
constexpr std::array<std::string_view, 3> kTensionUnits = {"N", "kN", "lbf"};
constexpr std::array<std::string_view, 5> kGlobalWords = {"none", "crs2", "direct_l", "mlsl", "isres"};
constexpr std::array<std::string_view, 5> kLocalWords = {"auto", "bobyqa", "nelder_mead", "cobyla", "sbplx"};


bool isTension(FitOutput output) { return output == FitOutput::TopTension || output == FitOutput::AnchorTension; }



std::string resolveScenePath(const std::string& fitPath, const std::string& scene) {
  const std::filesystem::path given(scene);
  if (given.is_absolute()) return given.string();
  return (std::filesystem::path(fitPath).parent_path() / given).lexically_normal().string();
}

// The scene's value at a key path, if it names a real number of the scene.
std::optional<double> sceneNumber(const nlohmann::json& sceneJson, const std::string& keyPath, std::string& problem) {
  const auto steps = parsePath(keyPath, problem);
  if (!steps) return std::nullopt;
  const nlohmann::json* node = &sceneJson;
  for (const PathStep& step : *steps) {
    if (step.index) {
      if (!node->is_array() || *step.index >= node->size()) return std::nullopt;
      node = &(*node)[*step.index];
    } else {
      if (!node->is_object() || !node->contains(step.key)) return std::nullopt;
      node = &(*node)[step.key];
    }
  }
  if (node->is_number_float()) return node->get<double>();
  problem = node->is_number() ? fmt::format("'{}' is a whole number: a fit parameter must be a real number", keyPath)
                              : fmt::format("'{}' is not a number of the scene", keyPath);
  return std::nullopt;
}

// The base value of a key that a parameter or a scaling names; logs why not when it has none.
std::optional<double> numericKey(FitReader& reader, const SceneDef& scene, const nlohmann::json& sceneJson,
                                 const std::string& keyPath, const YAML::Mark& keyMark, std::string_view what) {
  std::string problem;
  if (auto value = sceneNumber(sceneJson, keyPath, problem)) return value;
  if (problem.empty()) {
    // Not in the scene: the --set machinery says why (unknown key with a suggestion,
    // index out of range, ...), located at the key.
    SceneDef scratch = scene;
    ReadLog overrideLog;
    applyOverrideNode(keyPath, keyMark, YAML::Load("0"), reader.path(), scratch, overrideLog);
    for (const Diagnostic& diagnostic : overrideLog.sortedDiagnostics())
      reader.error(diagnostic.where, fmt::format("{}: {}", what, diagnostic.message));
    if (!overrideLog.empty()) return std::nullopt;
    problem = fmt::format("'{}' is not a number of the scene", keyPath);
  }
  reader.error(reader.at(keyMark), fmt::format("{}: {}", what, problem));
  return std::nullopt;
}

std::vector<FitScaling> readScales(FitReader& reader, const YAML::Node& node, const SceneDef& scene,
                                   const nlohmann::json& sceneJson, const std::string& what) {
  std::vector<FitScaling> scales;
  for (const FitOverride& entry : reader.overrides(node, what)) {
    FitScaling scaling{entry.keyPath, 1.0, 0.0};
    const auto value = numericKey(reader, scene, sceneJson, entry.keyPath, entry.keyMark, what);
    if (auto problem = parseLeaf(entry.value, scaling.power)) {
      reader.error(entry.value, fmt::format("{}.{}: {} (the power of the scaling)", what, entry.keyPath, *problem));
      continue;
    }
    if (!value) continue;
    scaling.sceneValue = *value;
    scales.push_back(scaling);
  }
  return scales;
}

// fitted.yaml writes the identified values over the scene file's own: they must be there.
void requireWritten(FitReader& reader, const FitParameter& parameter, const std::string& sceneText,
                    const std::string& scenePath) {
  std::vector<std::pair<std::string, double>> keys = {{parameter.keyPath, parameter.sceneValue}};
  for (const FitScaling& scaling : parameter.scales) keys.emplace_back(scaling.keyPath, scaling.sceneValue);
  for (const auto& [key, value] : keys)
    if (!findScalar(sceneText, key))
      reader.error(parameter.where, fmt::format("'{}' is not written in {}: write it there (its value now is {:g}), "
                                                "so that fitted.yaml can hold the identified value",
                                                key, scenePath, value));
}

std::vector<FitParameter> readParameters(FitReader& reader, const YAML::Node& root, const SceneDef& scene,
                                         const std::string& sceneText, const std::string& scenePath) {
  std::vector<FitParameter> parameters;
  const std::optional<YAML::Node> found = reader.nonEmptyList(root, "parameters");
  if (!found) return parameters;
  const YAML::Node& list = *found;
  const nlohmann::json sceneJson = sceneToJson(scene);
  for (std::size_t p = 0; p < list.size(); ++p) {
    const YAML::Node node = list[p];
    const std::string what = fmt::format("parameters[{}]", p);
    if (!reader.mapping(node, what, kParameterKeys)) continue;
    FitParameter parameter;
    if (!reader.read(node, "key", what, parameter.keyPath, true)) continue;
    parameter.where = reader.at(node["key"]);
    const auto sceneValue = numericKey(reader, scene, sceneJson, parameter.keyPath, node["key"].Mark(), what);
    bool ok = sceneValue.has_value();
    parameter.sceneValue = sceneValue.value_or(0.0);
    parameter.start = parameter.sceneValue;
    reader.read(node, "log", what, parameter.logScale, false);
    const YAML::Node bounds = node["bounds"];
    if (!bounds) {
      reader.error(node, fmt::format("missing required key 'bounds' in {}", what));
      ok = false;
    } else if (!bounds.IsSequence() || bounds.size() != 2) {
      reader.error(bounds, fmt::format("{}.bounds: expected [lower, upper], found {}", what, describeNode(bounds)));
      ok = false;
    } else {
      const bool numbers = !parseLeaf(bounds[0], parameter.lower) && !parseLeaf(bounds[1], parameter.upper);
      if (!numbers) {
        reader.error(bounds, fmt::format("{}.bounds: expected two numbers [lower, upper]", what));
        ok = false;
      } else if (!(parameter.lower < parameter.upper)) {
        reader.error(bounds, fmt::format("{}.bounds: the lower bound {:g} must be below the upper bound {:g}", what,
                                         parameter.lower, parameter.upper));
        ok = false;
      } else if (parameter.logScale && parameter.lower <= 0.0) {
        reader.error(bounds, fmt::format("{}.bounds: a log-scaled parameter needs a positive lower bound, found {:g}",
                                         what, parameter.lower));
        ok = false;
      }
    }
    const bool startGiven = reader.read(node, "start", what, parameter.start, false);
    if (ok && (parameter.start < parameter.lower || parameter.start > parameter.upper)) {
      reader.error(startGiven ? reader.at(node["start"]) : parameter.where,
                   startGiven ? fmt::format("{}.start: {:g} is outside the bounds [{:g}, {:g}]", what, parameter.start,
                                            parameter.lower, parameter.upper)
                              : fmt::format("{}: the scene's value {:g} is outside the bounds [{:g}, {:g}]: give a start",
                                            what, parameter.start, parameter.lower, parameter.upper));
    }
    if (ok && parameter.sceneValue == 0.0 && node["scales"])
      reader.error(node["scales"], fmt::format("{}.scales: the scene's value of {} is 0: nothing to scale from", what,
                                               parameter.keyPath));
    parameter.scales = readScales(reader, node["scales"], scene, sceneJson, what + ".scales");
    if (sceneValue) requireWritten(reader, parameter, sceneText, scenePath);
    // Two parameters (or a parameter and a scaling) on one value would fight over it.
    for (const FitParameter& other : parameters) {
      const auto clashes = [&](const std::string& key) {
        if (pathsOverlap(key, other.keyPath)) return true;
        return std::any_of(other.scales.begin(), other.scales.end(),
                           [&](const FitScaling& s) { return pathsOverlap(key, s.keyPath); });
      };
      if (clashes(parameter.keyPath) || std::any_of(parameter.scales.begin(), parameter.scales.end(),
                                                    [&](const FitScaling& s) { return clashes(s.keyPath); }))
        reader.error(parameter.where, fmt::format("{}: '{}' sets a value that the parameter '{}' already sets", what,
                                                  parameter.keyPath, other.keyPath));
    }
    parameters.push_back(std::move(parameter));
  }
  return parameters;
}

double siFromUnit(double value, std::string_view unit) {
  if (unit == "kN") return 1000.0 * value;
  if (unit == "lbf") return value * kNewtonsPerPoundForce;
  return value;
}

// The unit of a target or constraint value: N, kN or lbf for tensions (default N), none otherwise.
std::string readUnit(FitReader& reader, const YAML::Node& node, const std::string& what, FitOutput output) {
  const YAML::Node unitNode = node["unit"];
  if (!isTension(output)) {
    if (unitNode) reader.error(unitNode, fmt::format("{}.unit: {} is dimensionless: no unit", what, toString(output)));
    return "-";
  }
  const auto index = reader.word(node, "unit", what, kTensionUnits, false);
  return index ? std::string(kTensionUnits[*index]) : "N";
}

std::optional<FitOutput> readOutput(FitReader& reader, const YAML::Node& node, const std::string& what,
                                    FitStatistic& statistic) {
  const auto output = reader.word(node, "output", what, kOutputWords, true);
  const auto stat = reader.word(node, "statistic", what, kStatisticWords, true);
  if (!output || !stat) return std::nullopt;
  statistic = static_cast<FitStatistic>(*stat);
  const auto result = static_cast<FitOutput>(*output);
  if (result == FitOutput::Utilisation && statistic != FitStatistic::Max) {
    reader.error(node["statistic"], fmt::format("{}.statistic: the utilisation is recorded as its maximum only: "
                                                "statistic: max", what));
    return std::nullopt;
  }
  return result;
}

std::vector<FitTarget> readTargets(FitReader& reader, const YAML::Node& caseNode, const std::string& caseName,
                                   const std::string& caseWhat) {
  std::vector<FitTarget> targets;
  const YAML::Node list = caseNode["targets"];
  if (!list) return targets;
  if (!list.IsSequence()) {
    reader.error(list, fmt::format("{}.targets: expected a list, found {}", caseWhat, describeNode(list)));
    return targets;
  }
  for (std::size_t t = 0; t < list.size(); ++t) {
    const YAML::Node node = list[t];
    const std::string what = fmt::format("{}.targets[{}]", caseWhat, t);
    if (!reader.mapping(node, what, kTargetKeys)) continue;
    FitTarget target;
    const auto output = readOutput(reader, node, what, target.statistic);
    const bool valueRead = reader.read(node, "value", what, target.valueAsWritten, true);
    if (!output) continue;
    target.output = *output;
    target.unit = readUnit(reader, node, what, target.output);
    target.value = siFromUnit(target.valueAsWritten, target.unit);
    if (valueRead && !(target.value > 0.0))
      reader.error(node["value"], fmt::format("{}.value: {:g} must be positive: the objective compares "
                                              "log(ours / target)", what, target.valueAsWritten));
    const bool weightGiven = reader.read(node, "weight", what, target.weight, false);
    double uncertainty = 0.0;
    const bool uncertaintyGiven = reader.read(node, "uncertainty", what, uncertainty, false);
    if (weightGiven && uncertaintyGiven) {
      reader.error(node["uncertainty"], fmt::format("{}: give a weight or an uncertainty, not both", what));
    } else if (weightGiven && !(target.weight > 0.0)) {
      reader.error(node["weight"], fmt::format("{}.weight: {:g} must be positive", what, target.weight));
    } else if (uncertaintyGiven && !(uncertainty > 0.0)) {
      reader.error(node["uncertainty"], fmt::format("{}.uncertainty: {:g} must be positive", what, uncertainty));
    } else if (uncertaintyGiven && target.value > 0.0) {
      // An uncertainty u of the value (in its unit) is sigma = u / value of log(value).
      const double sigma = uncertainty / target.valueAsWritten;
      target.weight = 1.0 / (sigma * sigma);
      target.fromUncertainty = true;
    }
    target.label = fmt::format("{} {} {}", caseName, toString(target.output), toString(target.statistic));
    targets.push_back(std::move(target));
  }
  return targets;
}

std::vector<FitCase> readCases(FitReader& reader, const YAML::Node& root) {
  std::vector<FitCase> cases;
  const std::optional<YAML::Node> found = reader.nonEmptyList(root, "cases");
  if (!found) return cases;
  const YAML::Node& list = *found;
  for (std::size_t c = 0; c < list.size(); ++c) {
    const YAML::Node node = list[c];
    const std::string what = fmt::format("cases[{}]", c);
    if (!reader.mapping(node, what, kCaseKeys)) continue;
    FitCase fitCase;
    if (!reader.read(node, "name", what, fitCase.name, true)) continue;
    if (std::any_of(cases.begin(), cases.end(), [&](const FitCase& other) { return other.name == fitCase.name; }))
      reader.error(node["name"], fmt::format("{}.name: a second case named '{}'", what, fitCase.name));
    fitCase.set = reader.overrides(node["set"], what + ".set");
    fitCase.targets = readTargets(reader, node, fitCase.name, what);
    cases.push_back(std::move(fitCase));
  }
  return cases;
}

std::vector<FitConstraint> readConstraints(FitReader& reader, const YAML::Node& root, const std::vector<FitCase>& cases) {
  std::vector<FitConstraint> constraints;
  const YAML::Node list = root["constraints"];
  if (!list) return constraints;
  if (!list.IsSequence()) {
    reader.error(list, fmt::format("constraints: expected a list, found {}", describeNode(list)));
    return constraints;
  }
  for (std::size_t k = 0; k < list.size(); ++k) {
    const YAML::Node node = list[k];
    const std::string what = fmt::format("constraints[{}]", k);
    if (!reader.mapping(node, what, kConstraintKeys)) continue;
    FitConstraint constraint;
    std::string caseName;
    if (reader.read(node, "case", what, caseName, false)) {
      const auto found =
          std::find_if(cases.begin(), cases.end(), [&](const FitCase& fitCase) { return fitCase.name == caseName; });
      if (found == cases.end()) {
        std::vector<std::string_view> names;
        for (const FitCase& fitCase : cases) names.push_back(fitCase.name);
        const auto suggestion = closestMatch(caseName, names);
        reader.error(node["case"], fmt::format("{}.case: no case named '{}'{}", what, caseName,
                                               suggestion ? fmt::format(" (did you mean '{}'?)", *suggestion) : ""));
        continue;
      }
      constraint.cases.push_back(static_cast<std::size_t>(found - cases.begin()));
    } else {
      for (std::size_t c = 0; c < cases.size(); ++c) constraint.cases.push_back(c);
    }
    const auto output = readOutput(reader, node, what, constraint.statistic);
    double atMost = 0.0, atLeast = 0.0;
    const bool hasAtMost = reader.read(node, "at_most", what, atMost, false);
    const bool hasAtLeast = reader.read(node, "at_least", what, atLeast, false);
    if (hasAtMost == hasAtLeast) {
      reader.error(node, fmt::format("{}: give one of 'at_most' and 'at_least'", what));
      continue;
    }
    if (!output) continue;
    constraint.output = *output;
    constraint.atMost = hasAtMost;
    const std::string unit = readUnit(reader, node, what, constraint.output);
    constraint.limit = siFromUnit(hasAtMost ? atMost : atLeast, unit);
    constraint.label = fmt::format("{} {} {} {} {:g}{}", caseName.empty() ? "every case" : caseName,
                                   toString(constraint.output), toString(constraint.statistic),
                                   hasAtMost ? "<=" : ">=", hasAtMost ? atMost : atLeast,
                                   unit == "-" ? "" : " " + unit);
    constraints.push_back(std::move(constraint));
  }
  return constraints;
}

FitSearch readSearch(FitReader& reader, const YAML::Node& root) {
  FitSearch search;
  const YAML::Node node = root["search"];
  if (!node || !reader.mapping(node, "search", kSearchKeys)) return search;
  int seed = static_cast<int>(search.seed);
  if (reader.read(node, "seed", "search", seed, false)) {
    if (seed < 0) reader.error(node["seed"], "search.seed: must not be negative");
    search.seed = static_cast<unsigned>(std::max(seed, 0));
  }
  const auto positive = [&](const YAML::Node& parent, std::string_view key, const std::string& what, auto& value) {
    if (reader.read(parent, key, what, value, false) && !(value > 0))
      reader.error(parent[std::string(key)], fmt::format("{}.{}: must be positive", what, key));
  };
  if (const YAML::Node global = node["global"]; global && reader.mapping(global, "search.global", kGlobalKeys)) {
    if (auto index = reader.word(global, "algorithm", "search.global", kGlobalWords, false))
      search.global = static_cast<GlobalAlgorithm>(*index);
    positive(global, "evaluations", "search.global", search.globalEvaluations);
    if (reader.read(global, "population", "search.global", search.globalPopulation, false) &&
        search.globalPopulation < 0)
      reader.error(global["population"], "search.global.population: must not be negative (0: NLopt's default)");
    positive(global, "constraint_penalty", "search.global", search.constraintPenalty);
    search.globalSet = reader.overrides(global["set"], "search.global.set");
  }
  if (const YAML::Node local = node["local"]; local && reader.mapping(local, "search.local", kLocalKeys)) {
    if (auto index = reader.word(local, "algorithm", "search.local", kLocalWords, false))
      search.local = static_cast<LocalAlgorithm>(*index);
    positive(local, "evaluations", "search.local", search.localEvaluations);
    positive(local, "relative_tolerance", "search.local", search.localRelativeTolerance);
    positive(local, "initial_step", "search.local", search.localInitialStep);
  }
  return search;
}

// Each case's scene at the start and with each parameter at either bound must be valid:
// the search will go there.
void checkCaseScenes(FitReader& reader, const FitDef& fit) {
  std::vector<double> values;
  for (const FitParameter& parameter : fit.parameters) values.push_back(parameter.start);
  for (const FitCase& fitCase : fit.cases) {
    for (std::size_t p = 0; p <= fit.parameters.size(); ++p) {
      for (int end = 0; end < (p < fit.parameters.size() ? 2 : 1); ++end) {
        std::vector<double> probe = values;
        std::string where = "at the start values";
        if (p < fit.parameters.size()) {
          probe[p] = end == 0 ? fit.parameters[p].lower : fit.parameters[p].upper;
          where = fmt::format("with {} = {:g} (its {} bound)", fit.parameters[p].keyPath, probe[p],
                              end == 0 ? "lower" : "upper");
        }
        // Both stages' scenes: the global stage's overrides may make or unmake a problem.
        std::vector<DefIssue> issues = caseSceneIssues(fit, fitCase, probe, {});
        if (issues.empty()) issues = caseSceneIssues(fit, fitCase, probe, fit.search.globalSet);
        if (issues.empty()) continue;
        const SourceLocation at = p < fit.parameters.size() ? fit.parameters[p].where : SourceLocation{fit.path};
        reader.error(at, fmt::format("case '{}' {} is not a valid scene: {}: {}", fitCase.name, where,
                                     issues.front().keyPath, issues.front().message));
        return;  // one example says it; the same problem would repeat for every case
      }
    }
  }
}

}  // namespace

const char* toString(FitOutput output) {
  return kOutputWords[static_cast<std::size_t>(output)].data();
}

const char* toString(FitStatistic statistic) {
  return kStatisticWords[static_cast<std::size_t>(statistic)].data();
}

FitDef loadFit(const std::string& path, const std::vector<std::string>& sceneOverrides) {
  ReadLog log;
  FitReader reader(path, log);
  const YAML::Node root = reader.parse();
  reader.mapping(root, "the top level of a fit file", kTopKeys);

  FitDef fit;
  fit.path = path;
  std::string scene;
  reader.read(root, "name", "the top level", fit.name, true);
  reader.read(root, "scene", "the top level", scene, true);
  fit.set = reader.overrides(root["set"], "set");
  std::vector<FitCase> cases = readCases(reader, root);
  fit.search = readSearch(reader, root);
  if (const YAML::Node node = root["sensitivity"]; node && reader.mapping(node, "sensitivity", kSensitivityKeys)) {
    if (reader.read(node, "relative_step", "sensitivity", fit.sensitivityRelativeStep, false) &&
        !(fit.sensitivityRelativeStep > 0.0 && fit.sensitivityRelativeStep < 0.5))
      reader.error(node["relative_step"], "sensitivity.relative_step: expected a number in (0, 0.5)");
  }
  // Without a scene there is nothing to check the key paths against.
  if (scene.empty() || fit.name.empty()) throw SceneError(log.sortedDiagnostics());
  fit.scenePath = resolveScenePath(path, scene);
  if (!std::filesystem::is_regular_file(fit.scenePath)) {
    reader.error(root["scene"], fmt::format("scene: no scene file at '{}'", fit.scenePath));
    throw SceneError(log.sortedDiagnostics());
  }
  fit.sceneText = readText(fit.scenePath);
  const LoadedScene loaded = loadSceneDetailed(fit.scenePath, sceneOverrides);
  fit.baseScene = loaded.scene;
  // Each override knows where the scene wrote its keys, so that one that leaves them
  // meaningless (a case's `anchor.type: fixed` over the scene's sinker) is refused at them.
  ReadLog baseLog(loaded.origins);
  for (const FitOverride& entry : fit.set)
    applyOverrideNode(entry.keyPath, entry.keyMark, entry.value, path, fit.baseScene, baseLog);
  refuseKeysThatNoLongerApply(fit.baseScene, baseLog, "the fit's set");
  log.append(baseLog);
  std::set<std::string> refusedPlaces;  // once per place, not once per case
  for (const Diagnostic& diagnostic : baseLog.sortedDiagnostics()) refusedPlaces.insert(diagnostic.format());
  fit.fittedName = fit.baseScene.name + "_fitted";
  reader.read(root, "fitted_name", "the top level", fit.fittedName, false);
  fit.parameters = readParameters(reader, root, fit.baseScene, fit.sceneText, fit.scenePath);
  for (FitCase& fitCase : cases) {
    fitCase.scene = fit.baseScene;
    ReadLog caseLog(baseLog.origins());
    for (const FitOverride& entry : fitCase.set)
      applyOverrideNode(entry.keyPath, entry.keyMark, entry.value, path, fitCase.scene, caseLog);
    refuseKeysThatNoLongerApply(fitCase.scene, caseLog, "the fit's and the case's set");
    for (const Diagnostic& diagnostic : caseLog.sortedDiagnostics())
      if (refusedPlaces.insert(diagnostic.format()).second) log.error(diagnostic.where, diagnostic.message);
    for (const FitParameter& parameter : fit.parameters)
      for (const FitOverride& entry : fitCase.set)
        if (pathsOverlap(entry.keyPath, parameter.keyPath))
          reader.error(reader.at(entry.keyMark), fmt::format("case '{}' sets '{}', which the fit identifies",
                                                             fitCase.name, entry.keyPath));
  }
  fit.constraints = readConstraints(reader, root, cases);
  fit.cases = std::move(cases);
  const bool anyTarget = std::any_of(fit.cases.begin(), fit.cases.end(),
                                     [](const FitCase& fitCase) { return !fitCase.targets.empty(); });
  if (!fit.cases.empty() && !anyTarget && log.empty()) reader.error(root["cases"], "cases: no case has a target: nothing to fit");
  {
    SceneDef scratch = fit.baseScene;
    for (const FitOverride& entry : fit.search.globalSet)
      applyOverrideNode(entry.keyPath, entry.keyMark, entry.value, path, scratch, log);
  }
  if (log.empty()) checkCaseScenes(reader, fit);
  if (!log.empty()) throw SceneError(log.sortedDiagnostics());
  return fit;
}

}  // namespace buoysim::study
