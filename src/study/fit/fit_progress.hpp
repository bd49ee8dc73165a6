// What a fit tells its caller after each evaluation (FitEvaluatorOptions::progress), and the
// one-line text of it that `buoysim fit` prints on stderr and buoysim.fit can show. The
// engine prints nothing itself: the front end decides where the line goes.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

namespace buoysim::study {

struct FitDef;
struct FitEvaluation;

struct FitProgress {
  const FitEvaluation* evaluation = nullptr;  // the one just made (or read from the cache)
  std::size_t newEvaluations = 0;             // run so far, this time
  std::size_t cachedEvaluations = 0;          // read from the cache so far
  std::optional<double> bestFeasibleObjective;
  double elapsed_s = 0.0;                     // since the evaluator was made
  std::optional<double> eta_s;                // none until a run's cost is known
};

// Called on the thread that drives the search. It may throw FitStopped to stop the fit
// (every evaluation so far is in the cache); anything else it throws passes through the
// search uncaught, so a front end that calls into another language catches its own errors.
using FitProgressSink = std::function<void(const FitProgress&)>;

// "fit paper_fit: evaluation 12 (global, 12 new, 0 cached), objective 0.5208, best 0.5208,
// 41s elapsed, ETA 6m12s"
std::string fitProgressLine(const FitDef& fit, const FitProgress& progress);

}  // namespace buoysim::study
