// Assessment files (`*.assess.yaml`, study/assessment/assessment_def.hpp): read with the scenes' reader,
// checked, and turned into runs: every condition and design storm x seed is one ordinary
// scene, the named scene with the file's `set` and then the case's `waves`, `current` and
// `wind` applied as --set applies them.
//
//   const Assessment assessment = loadAssessment("scenes/harbour_entrance.assess.yaml");
//   for (const AssessmentRun& run : assessment.runs) ... run.scene ...
//
// Every problem is reported as "file:line:col: error: ..." (SceneError), before anything runs:
// the file's keys and values; probabilities that do not sum to 1 within 1e-6, at the
// conditions table; a key a condition sets that the scene refuses, at that key; and a segment
// that lacks what a check needs (a chain's breaking strength for the fatigue check), at the
// segment in the scene file.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "scene/scene_loader.hpp"
#include "study/assessment/assessment_def.hpp"

namespace buoysim::study {

// The probabilities of a site's conditions sum to 1 within this.
inline constexpr double kProbabilityTolerance = 1.0e-6;

// A condition of the site or a design storm, as the report and the checks know it.
struct AssessmentCase {
  std::string name;
  bool designStorm = false;
  double probability = 0.0;       // conditions: as given, or hours_per_year / 8766 h
  double hoursPerYear = 0.0;      // conditions: as given, or probability x 8766 h
  double returnPeriod_years = 0.0;  // design storms
  int seeds = 1;
};

struct AssessmentRun {
  std::size_t index = 0;      // in runs: the cases in file order (conditions, then storms), seeds within
  std::string id;             // "<case name>_s<seed number>": the run's folder and scene name
  std::size_t caseIndex = 0;  // into Assessment::cases
  int seedNumber = 1;         // 1 .. the case's seeds
  SceneDef scene;             // the scene with `set`, the case's sections and its seed applied
};

struct Assessment {
  AssessmentDef def;         // as read, with where each of its values was written (origins)
  ValueOrigins origins;
  std::string path;          // the file as given
  std::string name;
  std::string description;
  std::string scenePath;     // resolved against the assessment file's folder
  LoadedScene scene;         // the named scene with the command line's overrides, and where each value came from
  double designLife_years = 0.0;
  std::vector<AssessmentCase> cases;
  std::vector<AssessmentRun> runs;
  ChecksDef checks;
};

// Reads and checks the assessment file; sceneOverrides (--set) apply to the scene before the
// file's `set`. Throws SceneError listing every problem.
Assessment loadAssessment(const std::string& path, const std::vector<std::string>& sceneOverrides = {});

// The files the assessment reads, each once: the assessment file, the scene file, then the data
// tables its runs read (waves.file of a spectrum or record sea, top.file of a prescribed
// table motion), as the loader opened them. A Dask worker is sent their bytes
// (buoysim/assessment.py).
std::vector<std::filesystem::path> assessmentInputFiles(const Assessment& assessment);

// The unit of an assessment file's key (its last path step): "years", "h", "m", "deg", "-"
// for a number without one, "" for a word or a section; "?" for a key it does not know.
std::string assessmentUnitOf(std::string_view key);

}  // namespace buoysim::study
