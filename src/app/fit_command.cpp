// `buoysim fit FILE.fit.yaml [-o DIR] [--set ...] [--threads K] [--fresh] [--stop-after N]`:
// identifies the fit file's parameters from its targets (study/fit/fit_run.hpp) and prints
// the progress line, the answer and the files written.
#include <fmt/core.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "app/scene_options.hpp"
#include "study/fit/fit_file.hpp"
#include "study/fit/fit_progress.hpp"
#include "study/fit/fit_run.hpp"

namespace buoysim::app {

namespace {

struct FitOptions {
  std::string fitPath;
  std::vector<std::string> overrides;
  std::string outputDir;
  unsigned threads = 0;
  bool fresh = false;
  bool force = false;
  std::size_t stopAfter = 0;  // 0: no limit
};

// The progress line on stderr: redrawn in place on a terminal, else every tenth (and the
// first) on a line of its own, so that a log keeps a trace without thousands of lines.
class ProgressLine {
 public:
  void show(const std::string& line, std::size_t evaluationNumber) {
    if (terminal_) {
      fmt::print(stderr, "\r{:<130}", line);
      open_ = true;
    } else if (evaluationNumber % 10 == 0 || evaluationNumber == 1) {
      fmt::print(stderr, "{}\n", line);
    }
    std::fflush(stderr);
  }
  void finish() {
    if (open_) fmt::print(stderr, "\n");
    open_ = false;
  }

 private:
  bool terminal_ = ::isatty(STDERR_FILENO) == 1;
  bool open_ = false;
};

int runFit(const FitOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const study::FitDef fit = study::loadFit(options.fitPath, options.overrides);  // every input problem before any run
  ProgressLine progress;
  study::FitRunOptions runOptions;
  runOptions.outputDir =
      options.outputDir.empty() ? study::defaultFitOutputDir(fit) : std::filesystem::path(options.outputDir);
  runOptions.force = options.force;
  runOptions.fresh = options.fresh;
  runOptions.threads = options.threads;
  if (options.stopAfter > 0) runOptions.stopAfterNew = options.stopAfter;
  runOptions.stopRequested = pollInterrupt;
  runOptions.progress = [&](const study::FitProgress& state) {
    progress.show(study::fitProgressLine(fit, state), state.evaluation->number);
  };
  runOptions.started = started;
  study::FitRun run(fit, runOptions);
  installInterruptHandlers();
  const study::FitEvaluator& evaluator = run.evaluator();
  if (!evaluator.cacheNote().empty()) fmt::print(stderr, "buoysim: note: {}\n", evaluator.cacheNote());
  if (evaluator.cacheEntriesAtStart() > 0)
    fmt::print(stderr, "buoysim: note: resuming: {} evaluations in {}\n", evaluator.cacheEntriesAtStart(),
               run.cachePath().string());

  std::optional<study::FitFiles> files;
  try {
    files = run.run();
  } catch (const study::FitStopped& stop) {
    progress.finish();
    const bool signalled = interruptRequested();
    fmt::print(stderr, "buoysim: fit '{}' {}{} after {} evaluations ({} new); {} keeps them: the same command resumes\n",
               fit.name, stop.what(), signalled ? "" : " (--stop-after)", evaluator.history().size(),
               evaluator.newEvaluations(), run.cachePath().string());
    return signalled ? interruptExitCode() : kExitOk;
  }
  progress.finish();

  const study::FitOutcome& outcome = run.outcome();
  const study::FitEvaluation& best = *outcome.search.best;
  fmt::print("fit '{}': objective {:.4f} -> {:.4f}{}; {} evaluations ({} new, {} from the cache), {:.0f} s wall\n",
             fit.name, outcome.search.start->score.objective, best.score.objective,
             outcome.search.feasible ? "" : " (constraints NOT met)", evaluator.history().size(),
             evaluator.newEvaluations(), evaluator.cachedEvaluations(), outcome.wall_s);
  for (std::size_t p = 0; p < fit.parameters.size(); ++p) {
    const study::ParameterSensitivity& s = outcome.sensitivity.parameters[p];
    fmt::print("  {} = {:.6g}{}: {}\n", fit.parameters[p].keyPath, best.values[p],
               s.standardError ? fmt::format(" +- {:.2g}", *s.standardError) : std::string(), s.verdict);
  }
  for (const auto& path : {files->fittedScene, files->reportMarkdown, files->reportJson})
    fmt::print("wrote {}\n", path.string());
  for (const auto& path : files->figures) fmt::print("wrote {}\n", path.string());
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
