// The fit's objective and constraints on the statistics of its cases' runs.
//
// Objective (default and only form): the weighted RMS of the log ratios,
//   J = sqrt( sum_i w_i r_i^2 / sum_i w_i ),   r_i = ln(ours_i / target_i),
// so that J = 0.1 means "about 10 % off on average", whatever the size of each value.
// A constraint's margin is limit - value (at_most) or value - limit (at_least), over the
// worst of its cases: >= 0 when it holds.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/fit/fit_file.hpp"
#include "study/parallel_runs.hpp"

namespace buoysim::study {

// What a target or constraint can read from one case's run, over its analysis window.
struct CaseStatistics {
  bool completed = false;
  std::string failure;                       // why not, when not completed
  std::array<double, 4> top_N{};             // mean, max, min, std (FitStatistic order)
  std::array<double, 4> anchor_N{};
  std::array<double, 4> buoyDraftFraction{}; // draft / hull height
  double maxUtilisation = 0.0;

  double value(FitOutput output, FitStatistic statistic) const;
};

CaseStatistics caseStatisticsOf(const RunOutcome& outcome, double hullHeight_m);
CaseStatistics failedCase(std::string failure);
nlohmann::json toJson(const CaseStatistics& statistics);
CaseStatistics caseStatisticsFromJson(const nlohmann::json& json);

// The objective given to the search when a case failed (no statics, a diverged run, an
// invalid scene): far above any log ratio a fit meets (e^10 = a factor 22000).
inline constexpr double kFailedObjective = 10.0;

struct FitScore {
  bool completed = false;              // every case completed
  double objective = kFailedObjective;
  std::vector<double> residuals;       // r_i per target, in the order of cases then targets
  std::vector<double> constraintMargins;  // per constraint; >= 0 holds
};

// The targets of all cases, in the order of the residuals.
std::vector<const FitTarget*> allTargets(const FitDef& fit);

FitScore scoreCases(const FitDef& fit, const std::vector<CaseStatistics>& cases);

// The constraint's value over the worst of its cases (the largest for at_most).
double constraintValue(const FitConstraint& constraint, const std::vector<CaseStatistics>& cases);

}  // namespace buoysim::study
