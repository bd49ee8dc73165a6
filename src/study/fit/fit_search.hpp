// The search for a fit's parameters with NLopt, in two stages over the unit cube of the
// search coordinates (each parameter mapped linearly, or by its log, from its bounds to
// [0, 1]):
//  - global: CRS2 (controlled random search with local mutation), DIRECT-L, MLSL (with
//    BOBYQA) or ISRES over the whole box, on the objective plus a quadratic penalty of
//    any constraint violated, with the fit file's search.global.set (e.g. shorter runs);
//  - local: from the best point of the global stage, on the full cases; BOBYQA (Powell's
//    quadratic models) without constraints, COBYLA (linear approximations, honouring the
//    constraints) with them, or as the fit file asks.
// The answer is the best full evaluation that meets every constraint (the least
// violating one when none does).
#pragma once

#include <string>
#include <vector>

#include "study/fit/fit_evaluator.hpp"
#include "study/fit/fit_file.hpp"

namespace buoysim::study {

struct FitSearchResult {
  const FitEvaluation* start = nullptr;  // the full cases at the start values
  const FitEvaluation* best = nullptr;
  bool feasible = false;                 // best meets every constraint
  std::string globalStage;               // what each stage did, for the report
  std::string localStage;
};

// Search coordinates: 0 at the lower bound, 1 at the upper (in log(value) for a log parameter).
double toUnit(const FitParameter& parameter, double value);
double fromUnit(const FitParameter& parameter, double unit);

// Runs both stages; FitStopped passes through (the cache keeps what was done).
FitSearchResult searchFit(const FitDef& fit, FitEvaluator& evaluator);

// Evaluations the search plans at most, of the global stage's runs and of the full cases
// (the start, the local stage, the sensitivities), for the progress line's ETA.
struct PlannedEvaluations {
  std::size_t global = 0;
  std::size_t full = 0;
};
PlannedEvaluations plannedSearchEvaluations(const FitDef& fit);

}  // namespace buoysim::study
