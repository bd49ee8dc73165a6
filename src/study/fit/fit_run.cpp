#include "study/fit/fit_run.hpp"

#include <utility>

#include "study/fit/fit_search.hpp"
#include "study/fit/fit_sensitivity.hpp"
#include "study/output_folder.hpp"

namespace buoysim::study {

namespace {

// The folder claimed and the stale cache removed before the evaluator reads it.
std::filesystem::path preparedCache(const FitRunOptions& options) {
  claimOutputDir(options.outputDir, options.force);
  const std::filesystem::path cachePath = options.outputDir / kFitCacheName;
  if (options.fresh) std::filesystem::remove(cachePath);
  return cachePath;
}

FitEvaluatorOptions evaluatorOptions(const FitDef& fit, const FitRunOptions& options,
                                     const std::filesystem::path& cachePath) {
  FitEvaluatorOptions evaluator;
  evaluator.cachePath = cachePath;
  evaluator.threads = options.threads;
  evaluator.stopAfterNew = options.stopAfterNew;
  const PlannedEvaluations planned = plannedSearchEvaluations(fit);
  evaluator.plannedGlobal = planned.global;
  evaluator.plannedFull = planned.full;
  evaluator.stopRequested = options.stopRequested;
  evaluator.progress = options.progress;
  return evaluator;
}

}  // namespace

std::filesystem::path defaultFitOutputDir(const FitDef& fit) { return std::filesystem::path("output") / fit.name; }

FitRun::FitRun(const FitDef& fit, FitRunOptions options)
    : fit_(fit),
      cachePath_(preparedCache(options)),
      outputDir_(options.outputDir),
      started_(options.started.value_or(std::chrono::steady_clock::now())),
      evaluator_(fit, evaluatorOptions(fit, options, cachePath_)) {
  outcome_.fit = &fit_;
  outcome_.evaluator = &evaluator_;
}

FitFiles FitRun::run() {
  outcome_.search = searchFit(fit_, evaluator_);
  outcome_.sensitivity = computeSensitivity(fit_, evaluator_, *outcome_.search.best);
  outcome_.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  return writeFitOutputs(outcome_, outputDir_);
}

}  // namespace buoysim::study
