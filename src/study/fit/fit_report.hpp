// What `buoysim fit` writes into its output folder, each file atomically:
//   fitted.yaml                    the base scene file with the identified values (fitted_scene.hpp)
//   fit_report.md, fit_report.json objective before and after; per target measured, before,
//                                  after, difference; constraint margins; the parameters with
//                                  their standard errors, correlations and plain-words verdicts;
//                                  evaluations and wall time
//   fit_convergence.png/.svg/.csv  the objective against the evaluation number
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/fit/fit_evaluator.hpp"
#include "study/fit/fit_file.hpp"
#include "study/fit/fit_search.hpp"
#include "study/fit/fit_sensitivity.hpp"

namespace buoysim::study {

struct FitOutcome {
  const FitDef* fit = nullptr;
  const FitEvaluator* evaluator = nullptr;
  FitSearchResult search;
  FitSensitivity sensitivity;
  double wall_s = 0.0;
};

struct FitFiles {
  std::filesystem::path fittedScene, reportMarkdown, reportJson;
  std::vector<std::filesystem::path> figures;
};

nlohmann::json fitReportJson(const FitOutcome& outcome);
std::string fitReportMarkdown(const FitOutcome& outcome);
// The scene file's text with the fitted values and the comment saying where they came from.
std::string fittedSceneText(const FitOutcome& outcome);

FitFiles writeFitOutputs(const FitOutcome& outcome, const std::filesystem::path& outputDir);

}  // namespace buoysim::study
