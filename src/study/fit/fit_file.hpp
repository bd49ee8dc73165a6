// Fit files: which parameters of a scene to identify from which measured statistics.
//
//   name: paper_fit                     # output/<name>/ by default
//   scene: paper.yaml                   # relative to the fit file
//   fitted_name: paper_identified       # the name in fitted.yaml
//   set: {simulation.duration_s: 600}   # optional, applied to every case
//   parameters:
//     - key: line.segments[0].diameter_m
//       bounds: [0.024, 0.048]
//       log: true                       # searched in log(value)
//       start: 0.036                    # default: the scene's value
//       scales: {line.segments[0].mass_per_length_kg_m: 2}   # key x (value / scene's)^2
//   cases:
//     - name: h1_u030
//       set: {waves.height_m: 1.0, current.speed_m_s: 0.30}
//       targets:
//         - {output: top_tension, statistic: mean, value: 136, unit: lbf, weight: 1}
//   constraints:
//     - {case: h1_u300, output: buoy_draft_fraction, statistic: max, at_most: 0.9}
//   search: {global: {...}, local: {...}, seed: 1}
//   sensitivity: {relative_step: 0.01}
//
// Every key is checked; every problem is reported as "file:line:col: error: ..."
// (SceneError), before anything runs. The keys are documented in scenes/FIT.md.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "scene/scene_def.hpp"
#include "scene/scene_error.hpp"

namespace buoysim::study {

// What a target or a constraint reads from a case's run, over its analysis window.
enum class FitOutput {
  TopTension,         // tension at the buoy, N
  AnchorTension,      // tension at the anchor, N
  BuoyDraftFraction,  // draft s / hull height H_b (eq. 26): 1 = fully submerged
  Utilisation,        // largest T / B_s of any synthetic element (statistic: max only)
};
enum class FitStatistic { Mean, Max, Min, Std };

const char* toString(FitOutput output);
const char* toString(FitStatistic statistic);

// A scene key path and a YAML value written in the fit file, applied like --set.
struct FitOverride {
  std::string keyPath;
  YAML::Mark keyMark;
  YAML::Node value;
};

// Another key that follows a parameter as a power law: key = scene's key x (p / p0)^power,
// p0 the parameter's value in the scene (e.g. a rope's mass per length with its d^2).
struct FitScaling {
  std::string keyPath;
  double power = 1.0;
  double sceneValue = 0.0;  // the key's value in the base scene
};

struct FitParameter {
  std::string keyPath;
  double lower = 0.0;
  double upper = 0.0;
  bool logScale = false;    // searched (and its sensitivities taken) in log(value)
  double start = 0.0;       // default: sceneValue
  double sceneValue = 0.0;  // in the base scene (after the fit file's `set`)
  std::vector<FitScaling> scales;
  SourceLocation where;     // of its `key`
};

struct FitTarget {
  FitOutput output = FitOutput::TopTension;
  FitStatistic statistic = FitStatistic::Mean;
  double value = 0.0;       // SI (N), or dimensionless
  std::string unit;         // as written: "N", "lbf" or "-"
  double valueAsWritten = 0.0;
  double weight = 1.0;      // in the objective's sum; 1/sigma^2 of log(value) with an uncertainty
  bool fromUncertainty = false;
  std::string label;        // e.g. "h1_u030 top_tension max"
};

struct FitCase {
  std::string name;
  std::vector<FitOverride> set;   // after the fit file's `set`
  std::vector<FitTarget> targets;
  SceneDef scene;                 // the base scene with the file's and the case's `set`
};

struct FitConstraint {
  std::vector<std::size_t> cases;  // the cases it is checked on (all when `case` is absent)
  FitOutput output = FitOutput::BuoyDraftFraction;
  FitStatistic statistic = FitStatistic::Max;
  bool atMost = true;              // value <= limit, else value >= limit
  double limit = 0.0;              // SI or dimensionless
  std::string label;               // e.g. "h1_u300 buoy_draft_fraction max <= 0.9"
};

// NLopt's algorithms by the names a fit file uses.
enum class GlobalAlgorithm { None, Crs2, DirectL, Mlsl, Isres };
enum class LocalAlgorithm { Auto, Bobyqa, NelderMead, Cobyla, Sbplx };

struct FitSearch {
  GlobalAlgorithm global = GlobalAlgorithm::Crs2;
  int globalEvaluations = 100;
  int globalPopulation = 0;            // CRS2 / ISRES population; 0 = NLopt's default
  std::vector<FitOverride> globalSet;  // e.g. a shorter run for the global stage only
  LocalAlgorithm local = LocalAlgorithm::Auto;  // BOBYQA, or COBYLA with constraints
  int localEvaluations = 150;
  double localRelativeTolerance = 1e-4;         // xtol_rel in the search coordinates
  double localInitialStep = 0.1;                // of each parameter's span in search coordinates
  double constraintPenalty = 100.0;             // of the global stage: objective + penalty x violation^2
  unsigned seed = 1;                            // NLopt's random numbers: a fit is repeatable
};

struct FitDef {
  std::string path;       // the fit file as given
  std::string name;       // output/<name>/ by default
  std::string fittedName; // the name written into fitted.yaml (default: <scene name>_fitted)
  std::string scenePath;  // resolved against the fit file's folder
  std::string sceneText;  // the scene file as read, for fitted.yaml
  std::vector<FitOverride> set;
  SceneDef baseScene;     // the scene with the file's `set`
  std::vector<FitParameter> parameters;
  std::vector<FitCase> cases;
  std::vector<FitConstraint> constraints;
  FitSearch search;
  double sensitivityRelativeStep = 0.01;  // finite-difference step, of each parameter (search coordinates)
};

// Reads and checks the fit file and its scene; every case's scene, at the start values and
// at both ends of every bound, must be a valid scene. sceneOverrides (--set) apply to the
// scene before the file's `set`. Throws SceneError listing every problem.
FitDef loadFit(const std::string& path, const std::vector<std::string>& sceneOverrides = {});

}  // namespace buoysim::study
