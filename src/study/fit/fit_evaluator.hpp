// One evaluation of a fit: every case run at the same parameter values, all at once on a
// pool of threads through the sweep's code (runInParallel), scored on the targets and
// constraints. Evaluations are cached by their parameter values (exactly, bit for bit) in
// <output>/fit_cache.json, rewritten atomically after each new one, so that an interrupted
// fit started again repeats the same search (NLopt is seeded) and finds its first
// evaluations there instead of running them. The caller says when to stop
// (stopRequested) and hears of each evaluation (progress); the evaluator prints nothing.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "study/fit/fit_file.hpp"
#include "study/fit/fit_objective.hpp"
#include "study/fit/fit_progress.hpp"

namespace buoysim::study {

// Which runs an evaluation makes: the global stage's (the fit file's search.global.set
// applied, e.g. shorter runs) or the full cases.
enum class FitFidelity { Global, Full };

struct FitEvaluation {
  std::size_t number = 0;  // 1-based, in the order first asked for
  FitFidelity fidelity = FitFidelity::Full;
  std::string stage;       // "start", "global", "local", "sensitivity"
  std::vector<double> values;
  std::vector<CaseStatistics> cases;
  FitScore score;
  bool fromCache = false;  // read from fit_cache.json rather than run
  double wall_s = 0.0;     // of its runs (0 from the cache)
};

// Thrown when the evaluator stops the search: a stop request (Ctrl-C), the evaluation
// limit (--stop-after) or the progress sink. Every evaluation finished before it is in the
// cache.
class FitStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FitEvaluatorOptions {
  std::filesystem::path cachePath;            // empty: no cache on disk
  unsigned threads = 0;                       // 0: all cores
  std::optional<std::size_t> stopAfterNew;    // stop before running more new evaluations than this
  std::size_t plannedGlobal = 0;              // evaluations planned of each fidelity, for the
  std::size_t plannedFull = 0;                // progress's ETA
  // Polled before each evaluation and, from every thread, once per sample of its runs;
  // true stops the fit (FitStopped). Empty: never.
  std::function<bool()> stopRequested;
  FitProgressSink progress;                   // after each evaluation; empty: none
};

class FitEvaluator {
 public:
  FitEvaluator(const FitDef& fit, FitEvaluatorOptions options);

  // The evaluation at these values (a repeated request returns the first one).
  const FitEvaluation& evaluate(std::span<const double> values, FitFidelity fidelity, const std::string& stage);

  // Every evaluation asked for, in order; references stay valid as it grows.
  const std::deque<FitEvaluation>& history() const { return history_; }
  std::size_t newEvaluations() const { return newEvaluations_; }
  std::size_t cachedEvaluations() const { return history_.size() - newEvaluations_; }
  // Entries found in the cache file when the evaluator started; a note when it was not used.
  std::size_t cacheEntriesAtStart() const { return cacheEntriesAtStart_; }
  const std::string& cacheNote() const { return cacheNote_; }
  // The best objective so far among evaluations that meet every constraint.
  std::optional<double> bestFeasibleObjective() const { return bestFeasible_; }

 private:
  std::string keyOf(std::span<const double> values, FitFidelity fidelity) const;
  std::vector<CaseStatistics> runCases(std::span<const double> values, FitFidelity fidelity);
  void loadCache();
  void saveCache() const;
  void reportProgress(const FitEvaluation& evaluation) const;

  const FitDef& fit_;
  FitEvaluatorOptions options_;
  std::string fingerprint_;
  std::map<std::string, std::vector<CaseStatistics>> cache_;  // key -> the cases' statistics
  std::map<std::string, std::size_t> asked_;                  // key -> index in history_
  std::deque<FitEvaluation> history_;
  std::size_t newEvaluations_ = 0;
  std::array<std::size_t, 2> askedByFidelity_{};  // evaluations asked for, by FitFidelity
  std::array<std::size_t, 2> newByFidelity_{};    // of them run here
  std::array<double, 2> newWall_s_{};               // their wall time
  std::size_t cacheEntriesAtStart_ = 0;
  std::string cacheNote_;
  std::optional<double> bestFeasible_;
  std::chrono::steady_clock::time_point start_;
};

// Whether every constraint margin is at least -tolerance (relative to its limit).
bool meetsConstraints(const FitDef& fit, const FitScore& score, double tolerance = 1e-6);

}  // namespace buoysim::study
