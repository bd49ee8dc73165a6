// `buoysim fit FILE.fit.yaml [-o DIR] [--set ...] [--threads K] [--fresh] [--stop-after N]`:
// identifies the fit file's parameters from its targets (fit_file.hpp, fit_search.hpp) and
// writes the fitted scene, the report and the convergence figure (fit_report.hpp).
#include <fmt/core.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/commands.hpp"
#include "app/fit_evaluator.hpp"
#include "app/fit_file.hpp"
#include "app/fit_report.hpp"
#include "app/fit_search.hpp"
#include "app/fit_sensitivity.hpp"
#include "app/interrupt.hpp"
#include "study/output_folder.hpp"
#include "app/scene_options.hpp"

namespace buoysim::app {

using study::claimOutputDir;

namespace {

constexpr const char* kCacheName = "fit_cache.json";

struct FitOptions {
  std::string fitPath;
  std::vector<std::string> overrides;
  std::string outputDir;
  unsigned threads = 0;
  bool fresh = false;
  bool force = false;
  std::size_t stopAfter = 0;  // 0: no limit
};

int runFit(const FitOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const FitDef fit = loadFit(options.fitPath, options.overrides);  // every input problem before any run
  const std::filesystem::path outputDir =
      options.outputDir.empty() ? std::filesystem::path("output") / fit.name : std::filesystem::path(options.outputDir);
  claimOutputDir(outputDir, options.force);
  const std::filesystem::path cachePath = outputDir / kCacheName;
  if (options.fresh) std::filesystem::remove(cachePath);
  installInterruptHandlers();

  FitEvaluatorOptions evaluatorOptions;
  evaluatorOptions.cachePath = cachePath;
  evaluatorOptions.threads = options.threads;
  if (options.stopAfter > 0) evaluatorOptions.stopAfterNew = options.stopAfter;
  const PlannedEvaluations planned = plannedSearchEvaluations(fit);
  evaluatorOptions.plannedGlobal = planned.global;
  evaluatorOptions.plannedFull = planned.full;
  FitEvaluator evaluator(fit, evaluatorOptions);
  if (!evaluator.cacheNote().empty()) fmt::print(stderr, "buoysim: note: {}\n", evaluator.cacheNote());
  if (evaluator.cacheEntriesAtStart() > 0)
    fmt::print(stderr, "buoysim: note: resuming: {} evaluations in {}\n", evaluator.cacheEntriesAtStart(),
               cachePath.string());

  FitOutcome outcome;
  outcome.fit = &fit;
  outcome.evaluator = &evaluator;
  try {
    outcome.search = searchFit(fit, evaluator);
    outcome.sensitivity = computeSensitivity(fit, evaluator, *outcome.search.best);
  } catch (const FitStopped& stop) {
    evaluator.finishProgress();
    fmt::print(stderr, "buoysim: fit '{}' {} after {} evaluations ({} new); {} keeps them: the same command resumes\n",
               fit.name, stop.what(), evaluator.history().size(), evaluator.newEvaluations(), cachePath.string());
    return interruptRequested() ? interruptExitCode() : kExitOk;
  }
  evaluator.finishProgress();
  outcome.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const FitFiles files = writeFitOutputs(outcome, outputDir);

  const FitEvaluation& best = *outcome.search.best;
  fmt::print("fit '{}': objective {:.4f} -> {:.4f}{}; {} evaluations ({} new, {} from the cache), {:.0f} s wall\n",
             fit.name, outcome.search.start->score.objective, best.score.objective,
             outcome.search.feasible ? "" : " (constraints NOT met)", evaluator.history().size(),
             evaluator.newEvaluations(), evaluator.cachedEvaluations(), outcome.wall_s);
  for (std::size_t p = 0; p < fit.parameters.size(); ++p) {
    const ParameterSensitivity& s = outcome.sensitivity.parameters[p];
    fmt::print("  {} = {:.6g}{}: {}\n", fit.parameters[p].keyPath, best.values[p],
               s.standardError ? fmt::format(" +- {:.2g}", *s.standardError) : std::string(), s.verdict);
  }
  for (const auto& path : {files.fittedScene, files.reportMarkdown, files.reportJson})
    fmt::print("wrote {}\n", path.string());
  for (const auto& path : files.figures) fmt::print("wrote {}\n", path.string());
  return outcome.search.feasible ? kExitOk : kExitRuntimeFailure;
}

}  // namespace

void addFitCommand(CLI::App& app, int& exitCode) {
  auto options = std::make_shared<FitOptions>();
  CLI::App* command = app.add_subcommand("fit", "Identify unknown scene parameters from measured tension statistics "
                                                "(a fit file): NLopt search, fitted scene, report with sensitivities");
  command->add_option("fit", options->fitPath, "Fit file (YAML), e.g. scenes/paper.fit.yaml")->required();
  command->add_option("-o,--output", options->outputDir, "Output folder (default: output/<fit name>)");
  command->add_option("--set", options->overrides,
                      "Override a parameter of the fit's scene, e.g. --set line.elements=20 (repeatable)");
  command->add_option("--threads", options->threads, "Cases run at once (default: all cores)")->check(CLI::PositiveNumber);
  command->add_flag("--fresh", options->fresh, "Ignore and replace the evaluation cache (fit_cache.json)");
  command->add_option("--stop-after", options->stopAfter,
                      "Stop after N new evaluations, as Ctrl-C would (the cache keeps them; run again to resume)")
      ->check(CLI::PositiveNumber);
  addForceOption(*command, options->force);
  command->callback([options, &exitCode] { exitCode = runFit(*options); });
}

}  // namespace buoysim::app
