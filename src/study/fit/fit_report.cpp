#include "study/fit/fit_report.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "study/fit/fit_scenes.hpp"
#include "study/fit/fitted_scene.hpp"
#include "study/sweep_file.hpp"
#include "analysis/statistics.hpp"
#include "io/atomic_file.hpp"
#include "plot/convergence_figure.hpp"

namespace buoysim::study {

namespace {

// A value in the unit the fit file wrote it in.
double inWrittenUnit(double si, const std::string& unit) {
  if (unit == "lbf") return toPoundsForce(si);
  if (unit == "kN") return si / 1000.0;
  return si;
}

std::optional<double> statisticOf(const FitEvaluation& evaluation, std::size_t caseIndex, const FitTarget& target) {
  const CaseStatistics& statistics = evaluation.cases[caseIndex];
  if (!statistics.completed) return std::nullopt;
  return inWrittenUnit(statistics.value(target.output, target.statistic), target.unit);
}

nlohmann::json optionalJson(const std::optional<double>& value) {
  return value && std::isfinite(*value) ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

std::string optionalText(const std::optional<double>& value, const char* format = "{:.4g}") {
  return value && std::isfinite(*value) ? fmt::format(fmt::runtime(format), *value) : std::string("-");
}

// (ours / measured - 1) in percent.
std::optional<double> differencePercent(const std::optional<double>& ours, double measured) {
  if (!ours) return std::nullopt;
  return 100.0 * (*ours / measured - 1.0);
}

std::string signedPercent(const std::optional<double>& value) {
  return value ? fmt::format("{:+.1f} %", *value) : std::string("-");
}

std::optional<double> constraintAt(const FitConstraint& constraint, const FitEvaluation& evaluation) {
  for (std::size_t c : constraint.cases)
    if (!evaluation.cases[c].completed) return std::nullopt;
  return constraintValue(constraint, evaluation.cases);
}

std::string constraintUnit(const FitConstraint& constraint) {
  return constraint.output == FitOutput::TopTension || constraint.output == FitOutput::AnchorTension ? "N" : "-";
}

std::string parameterValueText(double value) { return fmt::format("{:.6g}", value); }

}  // namespace

nlohmann::json fitReportJson(const FitOutcome& outcome) {
  const FitDef& fit = *outcome.fit;
  const FitEvaluation& start = *outcome.search.start;
  const FitEvaluation& best = *outcome.search.best;
  const FitSensitivity& sensitivity = outcome.sensitivity;
  nlohmann::json parameters = nlohmann::json::array();
  for (std::size_t p = 0; p < fit.parameters.size(); ++p) {
    const FitParameter& parameter = fit.parameters[p];
    const ParameterSensitivity& s = sensitivity.parameters[p];
    nlohmann::json scales = nlohmann::json::array();
    for (const FitScaling& scaling : parameter.scales) scales.push_back({{"key", scaling.keyPath}, {"power", scaling.power}});
    nlohmann::json correlation = nlohmann::json::object();
    for (std::size_t q = 0; q < fit.parameters.size(); ++q)
      correlation[fit.parameters[q].keyPath] = optionalJson(sensitivity.correlation[p][q]);
    parameters.push_back({{"key", parameter.keyPath},
                          {"unit", unitOfKeyPath(parameter.keyPath)},
                          {"scene_value", parameter.sceneValue},
                          {"start", start.values[p]},
                          {"fitted", best.values[p]},
                          {"bounds", {parameter.lower, parameter.upper}},
                          {"log", parameter.logScale},
                          {"scales", scales},
                          {"standard_error", optionalJson(s.standardError)},
                          {"verdict", s.verdict},
                          {"explanation", s.explanation},
                          {"correlation", correlation}});
  }
  nlohmann::json targets = nlohmann::json::array();
  std::size_t residual = 0;
  for (std::size_t c = 0; c < fit.cases.size(); ++c) {
    for (const FitTarget& target : fit.cases[c].targets) {
      const auto before = statisticOf(start, c, target);
      const auto after = statisticOf(best, c, target);
      targets.push_back({{"case", fit.cases[c].name},
                         {"output", toString(target.output)},
                         {"statistic", toString(target.statistic)},
                         {"unit", target.unit},
                         {"weight", target.weight},
                         {"measured", target.valueAsWritten},
                         {"before", optionalJson(before)},
                         {"after", optionalJson(after)},
                         {"difference_before_percent", optionalJson(differencePercent(before, target.valueAsWritten))},
                         {"difference_after_percent", optionalJson(differencePercent(after, target.valueAsWritten))},
                         {"log_ratio_after", best.score.completed ? nlohmann::json(best.score.residuals[residual])
                                                                  : nlohmann::json(nullptr)}});
      ++residual;
    }
  }
  nlohmann::json constraints = nlohmann::json::array();
  for (std::size_t k = 0; k < fit.constraints.size(); ++k) {
    const FitConstraint& constraint = fit.constraints[k];
    const auto margin = [&](const FitEvaluation& e) {
      return e.score.completed ? std::optional<double>(e.score.constraintMargins[k]) : std::nullopt;
    };
    constraints.push_back({{"constraint", constraint.label},
                           {"limit", constraint.limit},
                           {"unit", constraintUnit(constraint)},
                           {"before", optionalJson(constraintAt(constraint, start))},
                           {"after", optionalJson(constraintAt(constraint, best))},
                           {"margin_before", optionalJson(margin(start))},
                           {"margin_after", optionalJson(margin(best))},
                           {"holds_after", best.score.completed && best.score.constraintMargins[k] >= 0.0}});
  }
  const FitEvaluator& evaluator = *outcome.evaluator;
  return {{"fit", fit.name},
          {"fit_file", fit.path},
          {"scene_file", fit.scenePath},
          {"fitted_scene", fit.fittedName},
          {"objective", {{"definition", "sqrt(sum w_i ln(ours_i/target_i)^2 / sum w_i)"},
                         {"before", start.score.objective},
                         {"after", best.score.objective},
                         {"constraints_met", outcome.search.feasible}}},
          {"search", {{"global", outcome.search.globalStage}, {"local", outcome.search.localStage},
                      {"seed", fit.search.seed}}},
          {"evaluations", {{"total", evaluator.history().size()},
                           {"new", evaluator.newEvaluations()},
                           {"from_cache", evaluator.cachedEvaluations()},
                           {"best", best.number},
                           {"cases_each", fit.cases.size()}}},
          {"wall_time_s", outcome.wall_s},
          {"parameters", parameters},
          {"targets", targets},
          {"constraints", constraints},
          {"sensitivity", {{"relative_step", sensitivity.relativeStep},
                           {"covariance_scale", sensitivity.fromUncertainties ? "1 (every target has an uncertainty)"
                                                                              : "residual variance"},
                           {"residual_scale", sensitivity.residualScale},
                           {"weighted_jacobian", sensitivity.weightedJacobian}}}};
}

std::string fitReportMarkdown(const FitOutcome& outcome) {
  const FitDef& fit = *outcome.fit;
  const FitEvaluation& start = *outcome.search.start;
  const FitEvaluation& best = *outcome.search.best;
  const FitEvaluator& evaluator = *outcome.evaluator;
  std::string md = fmt::format("# Fit '{}'\n\nFit file `{}`, scene `{}`; {} cases, {} targets, {} parameters.\n\n",
                               fit.name, fit.path, fit.scenePath, fit.cases.size(), allTargets(fit).size(),
                               fit.parameters.size());
  md += fmt::format("**Objective** (weighted RMS of ln(ours / target)): {:.4f} before, **{:.4f}** after{}.\n\n",
                    start.score.objective, best.score.objective,
                    outcome.search.feasible ? "" : " (no evaluated point meets every constraint: the least violating one)");
  md += fmt::format("Search: global {}; local {}. {} evaluations ({} new, {} from the cache), best at evaluation {}; "
                    "{:.0f} s wall time.\n\n",
                    outcome.search.globalStage, outcome.search.localStage, evaluator.history().size(),
                    evaluator.newEvaluations(), evaluator.cachedEvaluations(), best.number, outcome.wall_s);
  md += "## Parameters\n\n| parameter | unit | start | fitted | bounds | standard error | verdict |\n"
        "|---|---|---|---|---|---|---|\n";
  for (std::size_t p = 0; p < fit.parameters.size(); ++p) {
    const FitParameter& parameter = fit.parameters[p];
    const ParameterSensitivity& s = outcome.sensitivity.parameters[p];
    md += fmt::format("| `{}` | {} | {} | {} | {:g} - {:g}{} | {} | {} |\n", parameter.keyPath,
                      unitOfKeyPath(parameter.keyPath), parameterValueText(start.values[p]),
                      parameterValueText(best.values[p]), parameter.lower, parameter.upper,
                      parameter.logScale ? " (log)" : "", s.standardError ? parameterValueText(*s.standardError) : "∞",
                      s.verdict);
  }
  md += "\n";
  for (const ParameterSensitivity& s : outcome.sensitivity.parameters) md += fmt::format("- {}\n", s.explanation);
  for (const FitParameter& parameter : fit.parameters)
    for (const FitScaling& scaling : parameter.scales)
      md += fmt::format("- `{}` follows `{}` as its power {:g}.\n", scaling.keyPath, parameter.keyPath, scaling.power);
  md += fmt::format("\nStandard errors and correlations from s^2 (J^T W J)^-1 at the optimum, J by central differences "
                    "of relative step {:g}; s = {}.\n\n",
                    outcome.sensitivity.relativeStep,
                    outcome.sensitivity.fromUncertainties ? std::string("1 (every target gives its uncertainty)")
                                                          : fmt::format("{:.4f} (the residual scale)",
                                                                        outcome.sensitivity.residualScale));
  md += "### Correlation\n\n| |";
  for (std::size_t q = 0; q < fit.parameters.size(); ++q) md += fmt::format(" {} |", q + 1);
  md += "\n|---|";
  for (std::size_t q = 0; q < fit.parameters.size(); ++q) md += "---|";
  md += "\n";
  for (std::size_t p = 0; p < fit.parameters.size(); ++p) {
    md += fmt::format("| {} `{}` |", p + 1, fit.parameters[p].keyPath);
    for (std::size_t q = 0; q < fit.parameters.size(); ++q)
      md += fmt::format(" {} |", optionalText(outcome.sensitivity.correlation[p][q], "{:+.2f}"));
    md += "\n";
  }
  md += "\n## Targets\n\n| case | statistic | unit | weight | measured | before | after | difference before | "
        "difference after |\n|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < fit.cases.size(); ++c) {
    for (const FitTarget& target : fit.cases[c].targets) {
      const auto before = statisticOf(start, c, target);
      const auto after = statisticOf(best, c, target);
      md += fmt::format("| {} | {} {} | {} | {:g} | {:g} | {} | {} | {} | {} |\n", fit.cases[c].name,
                        toString(target.output), toString(target.statistic), target.unit, target.weight,
                        target.valueAsWritten, optionalText(before), optionalText(after),
                        signedPercent(differencePercent(before, target.valueAsWritten)),
                        signedPercent(differencePercent(after, target.valueAsWritten)));
    }
  }
  if (!fit.constraints.empty()) {
    md += "\n## Constraints\n\n| constraint | before | after | margin after | holds |\n|---|---|---|---|---|\n";
    for (std::size_t k = 0; k < fit.constraints.size(); ++k) {
      const FitConstraint& constraint = fit.constraints[k];
      md += fmt::format("| {} | {} | {} | {} | {} |\n", constraint.label, optionalText(constraintAt(constraint, start)),
                        optionalText(constraintAt(constraint, best)),
                        best.score.completed ? fmt::format("{:.4g}", best.score.constraintMargins[k]) : "-",
                        best.score.completed && best.score.constraintMargins[k] >= 0.0 ? "yes" : "no");
    }
  }
  for (std::size_t c = 0; c < fit.cases.size(); ++c)
    if (!best.cases[c].completed) md += fmt::format("\nCase '{}' failed at the fitted values: {}\n", fit.cases[c].name,
                                                    best.cases[c].failure);
  return md;
}

std::string fittedSceneText(const FitOutcome& outcome) {
  const FitDef& fit = *outcome.fit;
  const FitEvaluation& best = *outcome.search.best;
  std::vector<std::pair<std::string, std::string>> values = {{"name", fit.fittedName}};
  std::vector<std::string> header = {
      fmt::format("Identified by `buoysim fit {}` (fit '{}'): the scene {} with the values below written in.", fit.path,
                  fit.name, fit.scenePath),
      fmt::format("Objective (weighted RMS of ln(ours / target) over {} targets in {} cases): {:.4f} before, {:.4f} "
                  "after; report: fit_report.md.",
                  allTargets(fit).size(), fit.cases.size(), outcome.search.start->score.objective, best.score.objective)};
  for (const auto& [keyPath, value] : parameterAssignments(fit, best.values)) {
    values.emplace_back(keyPath, parameterValueText(value));
    header.push_back(fmt::format("  {} = {}", keyPath, parameterValueText(value)));
  }
  header.emplace_back();
  return rewriteScalars(fit.sceneText, values, header);
}

FitFiles writeFitOutputs(const FitOutcome& outcome, const std::filesystem::path& outputDir) {
  const FitDef& fit = *outcome.fit;
  FitFiles files;
  files.fittedScene = outputDir / "fitted.yaml";
  files.reportMarkdown = outputDir / "fit_report.md";
  files.reportJson = outputDir / "fit_report.json";
  writeFileAtomically(files.fittedScene, fittedSceneText(outcome));
  writeFileAtomically(files.reportJson, fitReportJson(outcome).dump(2) + "\n");
  writeFileAtomically(files.reportMarkdown, fitReportMarkdown(outcome));

  ConvergenceFigure figure;
  figure.title = fmt::format("Fit '{}': objective against evaluation ({} cases each)", fit.name, fit.cases.size());
  const std::vector<std::string> stageKeys = {"start", "global", "local", "sensitivity"};
  figure.stages = {"start", fit.search.globalSet.empty() ? "global stage" : "global stage (its shorter runs)",
                   "local stage", "sensitivities"};
  for (const FitEvaluation& evaluation : outcome.evaluator->history()) {
    const auto stage = static_cast<std::size_t>(
        std::find(stageKeys.begin(), stageKeys.end(), evaluation.stage) - stageKeys.begin());
    figure.points.push_back({static_cast<double>(evaluation.number), evaluation.score.objective,
                             std::min(stage, stageKeys.size() - 1), meetsConstraints(fit, evaluation.score),
                             evaluation.fidelity == FitFidelity::Full});
  }
  FigureOutput output;
  output.directory = outputDir;
  output.name = "fit_convergence";
  const FigureFiles written = writeConvergenceFigure(output, figure);
  files.figures = written.images;
  files.figures.insert(files.figures.end(), written.tables.begin(), written.tables.end());
  return files;
}

}  // namespace buoysim::study
