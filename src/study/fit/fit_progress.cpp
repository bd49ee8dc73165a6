#include "study/fit/fit_progress.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "study/fit/fit_evaluator.hpp"

namespace buoysim::study {

namespace {

std::string durationText(double seconds) {
  const auto total = static_cast<long>(std::lround(std::max(0.0, seconds)));
  if (total >= 3600) return fmt::format("{}h{:02}m", total / 3600, (total / 60) % 60);
  if (total >= 60) return fmt::format("{}m{:02}s", total / 60, total % 60);
  return fmt::format("{}s", total);
}

}  // namespace

std::string fitProgressLine(const FitDef& fit, const FitProgress& progress) {
  const FitEvaluation& evaluation = *progress.evaluation;
  const std::string best =
      progress.bestFeasibleObjective ? fmt::format("{:.4f}", *progress.bestFeasibleObjective) : std::string("-");
  return fmt::format("fit {}: evaluation {} ({}, {} new, {} cached), objective {:.4f}, best {}, {} elapsed, ETA {}",
                     fit.name, evaluation.number, evaluation.stage, progress.newEvaluations,
                     progress.cachedEvaluations, evaluation.score.objective, best, durationText(progress.elapsed_s),
                     progress.eta_s ? durationText(*progress.eta_s) : std::string("-"));
}

}  // namespace buoysim::study
