#include "study/fit/fit_objective.hpp"

#include <algorithm>
#include <cmath>

namespace buoysim::study {

namespace {

std::array<double, 4> statisticsArray(const RunningStatistics& statistics, double scale) {
  return {scale * statistics.mean(), scale * statistics.max(), scale * statistics.min(),
          scale * statistics.standardDeviation()};
}

nlohmann::json arrayJson(const std::array<double, 4>& values) { return nlohmann::json(values); }

std::array<double, 4> arrayFromJson(const nlohmann::json& json) { return json.get<std::array<double, 4>>(); }

}  // namespace

double CaseStatistics::value(FitOutput output, FitStatistic statistic) const {
  const auto index = static_cast<std::size_t>(statistic);
  switch (output) {
    case FitOutput::TopTension: return top_N[index];
    case FitOutput::AnchorTension: return anchor_N[index];
    case FitOutput::BuoyDraftFraction: return buoyDraftFraction[index];
    case FitOutput::Utilisation: return maxUtilisation;
  }
  return 0.0;
}

CaseStatistics caseStatisticsOf(const RunOutcome& outcome, double hullHeight_m) {
  if (outcome.status != RunStatus::Completed) return failedCase(outcome.failure.empty() ? toString(outcome.status)
                                                                                       : outcome.failure);
  if (outcome.top_N.count() == 0) return failedCase("no sample in the analysis window");
  CaseStatistics statistics;
  statistics.completed = true;
  statistics.top_N = statisticsArray(outcome.top_N, 1.0);
  statistics.anchor_N = statisticsArray(outcome.anchor_N, 1.0);
  statistics.buoyDraftFraction = statisticsArray(outcome.buoyDraft_m, 1.0 / hullHeight_m);
  statistics.maxUtilisation = outcome.maxUtilisation;
  return statistics;
}

CaseStatistics failedCase(std::string failure) {
  CaseStatistics statistics;
  statistics.failure = std::move(failure);
  return statistics;
}

nlohmann::json toJson(const CaseStatistics& statistics) {
  if (!statistics.completed) return {{"completed", false}, {"failure", statistics.failure}};
  return {{"completed", true},
          {"top_tension_N", arrayJson(statistics.top_N)},
          {"anchor_tension_N", arrayJson(statistics.anchor_N)},
          {"buoy_draft_fraction", arrayJson(statistics.buoyDraftFraction)},
          {"max_utilisation", statistics.maxUtilisation}};
}

CaseStatistics caseStatisticsFromJson(const nlohmann::json& json) {
  if (!json.at("completed").get<bool>()) return failedCase(json.at("failure").get<std::string>());
  CaseStatistics statistics;
  statistics.completed = true;
  statistics.top_N = arrayFromJson(json.at("top_tension_N"));
  statistics.anchor_N = arrayFromJson(json.at("anchor_tension_N"));
  statistics.buoyDraftFraction = arrayFromJson(json.at("buoy_draft_fraction"));
  statistics.maxUtilisation = json.at("max_utilisation").get<double>();
  return statistics;
}

std::vector<const FitTarget*> allTargets(const FitDef& fit) {
  std::vector<const FitTarget*> targets;
  for (const FitCase& fitCase : fit.cases)
    for (const FitTarget& target : fitCase.targets) targets.push_back(&target);
  return targets;
}

double constraintValue(const FitConstraint& constraint, const std::vector<CaseStatistics>& cases) {
  double worst = constraint.atMost ? -HUGE_VAL : HUGE_VAL;
  for (std::size_t c : constraint.cases) {
    const double value = cases[c].value(constraint.output, constraint.statistic);
    worst = constraint.atMost ? std::max(worst, value) : std::min(worst, value);
  }
  return worst;
}

FitScore scoreCases(const FitDef& fit, const std::vector<CaseStatistics>& cases) {
  FitScore score;
  score.completed = std::all_of(cases.begin(), cases.end(), [](const CaseStatistics& c) { return c.completed; });
  if (!score.completed) return score;
  double weightedSquares = 0.0;
  double weights = 0.0;
  for (std::size_t c = 0; c < fit.cases.size(); ++c) {
    for (const FitTarget& target : fit.cases[c].targets) {
      const double ours = cases[c].value(target.output, target.statistic);
      // A statistic of ours at zero (a std of a still buoy) is as far off as a failed case.
      const double residual = ours > 0.0 ? std::log(ours / target.value) : -kFailedObjective;
      score.residuals.push_back(residual);
      weightedSquares += target.weight * residual * residual;
      weights += target.weight;
    }
  }
  score.objective = std::min(kFailedObjective, std::sqrt(weightedSquares / weights));
  for (const FitConstraint& constraint : fit.constraints) {
    const double value = constraintValue(constraint, cases);
    score.constraintMargins.push_back(constraint.atMost ? constraint.limit - value : value - constraint.limit);
  }
  return score;
}

}  // namespace buoysim::study
