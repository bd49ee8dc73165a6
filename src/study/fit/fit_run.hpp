// A whole fit, as `buoysim fit` and buoysim.fit run it: the output folder claimed, the
// evaluation cache opened (or replaced, fresh), the search and the sensitivities at its
// answer through one FitEvaluator, and the outputs written (fit_report.hpp). The caller
// brings the stop request and the progress sink and prints (or returns) what it likes.
#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>

#include "study/fit/fit_evaluator.hpp"
#include "study/fit/fit_file.hpp"
#include "study/fit/fit_progress.hpp"
#include "study/fit/fit_report.hpp"

namespace buoysim::study {

inline constexpr const char* kFitCacheName = "fit_cache.json";

// output/<fit name>, where a fit writes when told nothing else.
std::filesystem::path defaultFitOutputDir(const FitDef& fit);

struct FitRunOptions {
  std::filesystem::path outputDir;
  bool force = false;                       // write into a folder that holds other outputs
  bool fresh = false;                       // ignore and replace the evaluation cache
  unsigned threads = 0;                     // cases run at once; 0: all cores
  std::optional<std::size_t> stopAfterNew;  // stop before running more new evaluations than this
  std::function<bool()> stopRequested;      // polled before each evaluation and during its runs
  FitProgressSink progress;                 // after each evaluation
  // When the fit began, for the report's wall time (default: when the FitRun is made).
  std::optional<std::chrono::steady_clock::time_point> started;
};

class FitRun {
 public:
  // Claims the output folder (claimOutputDir: UsageError if it holds another command's
  // outputs, unless force), removes the cache when fresh, then reads it.
  FitRun(const FitDef& fit, FitRunOptions options);
  FitRun(const FitRun&) = delete;
  FitRun& operator=(const FitRun&) = delete;

  const FitEvaluator& evaluator() const { return evaluator_; }
  const std::filesystem::path& cachePath() const { return cachePath_; }

  // Searches, takes the sensitivities at the answer and writes the outputs. FitStopped
  // (a stop request, the evaluation limit, the progress sink) passes through: the cache
  // keeps every evaluation finished, and the same fit started again resumes from them.
  FitFiles run();
  // The search's answer and its sensitivities, once run() returned.
  const FitOutcome& outcome() const { return outcome_; }

 private:
  const FitDef& fit_;
  std::filesystem::path cachePath_;
  std::filesystem::path outputDir_;
  std::chrono::steady_clock::time_point started_;
  FitEvaluator evaluator_;
  FitOutcome outcome_;
};

}  // namespace buoysim::study
