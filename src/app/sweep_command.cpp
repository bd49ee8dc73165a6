// `buoysim sweep SWEEP.yaml [--shard i/N] [--threads K] [-o DIR]` and
// `buoysim sweep --merge DIR... [-o DIR]`.
#include <fmt/core.h>

#include <memory>
#include <stdexcept>

#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "app/scene_options.hpp"
#include "console/progress_bar.hpp"
#include "study/output_folder.hpp"
#include "study/sweep_runner.hpp"

namespace buoysim::app {

using study::RunOutcome;
using study::Shard;
using study::SweepDef;
using study::SweepResult;
using study::claimOutputDir;
using study::loadSweep;
using study::mergeSweepShards;
using study::parseShard;
using study::runSweep;

namespace {

struct SweepOptions {
  std::string sweepPath;
  std::vector<std::string> overrides;
  std::string outputDir;
  std::string shard = "1/1";
  unsigned threads = 0;
  std::vector<std::string> mergeDirs;
  bool force = false;
};

int runSweepCommand(const SweepOptions& options) {
  const Shard shard = parseShard(options.shard);
  const SweepDef sweep = loadSweep(options.sweepPath, options.overrides);
  const std::filesystem::path outputDir =
      options.outputDir.empty() ? std::filesystem::path("output") / sweep.name : std::filesystem::path(options.outputDir);
  claimOutputDir(outputDir, options.force);
  installInterruptHandlers();
  console::ProgressBar progress;
  const SweepResult result = runSweep(sweep, outputDir, shard, options.threads, {interruptRequested, {}, &progress});
  std::size_t failed = 0;
  double runWall_s = 0.0;
  for (std::size_t r = 0; r < result.runs.size(); ++r) {
    const RunOutcome& outcome = result.outcomes[r];
    runWall_s += outcome.wallTime_s;
    if (outcome.status == RunStatus::Completed) continue;
    ++failed;
    fmt::print(stderr, "{}: {}: {}\n", result.runs[r]->id, toString(outcome.status), outcome.failure);
  }
  fmt::print("sweep '{}': {} of {} runs (shard {}), {} failed, {:.1f} s of run time\nwrote {}\n", sweep.name,
             result.runs.size(), sweep.runs.size(), options.shard, failed, runWall_s, result.table.string());
  if (result.ensemble) fmt::print("wrote {}\n", result.ensemble->string());
  if (interruptRequested()) return interruptExitCode();
  return failed == 0 ? kExitOk : kExitRuntimeFailure;
}

int mergeCommand(const SweepOptions& options) {
  std::vector<std::filesystem::path> directories(options.mergeDirs.begin(), options.mergeDirs.end());
  if (!options.outputDir.empty()) claimOutputDir(options.outputDir, options.force);
  const std::filesystem::path table = mergeSweepShards(directories, options.outputDir);
  fmt::print("merged {} shard folders\nwrote {}\n", directories.size(), table.string());
  return kExitOk;
}

}  // namespace

void addSweepCommand(CLI::App& app, int& exitCode) {
  auto options = std::make_shared<SweepOptions>();
  CLI::App* command = app.add_subcommand("sweep", "Run a family of scenes varying one or two parameters (a sweep "
                                                  "file), in parallel, into runs/<id>/ and sweep.csv");
  command->add_option("sweep", options->sweepPath, "Sweep file (YAML), e.g. scenes/fig7_current.sweep.yaml");
  command->add_option("-o,--output", options->outputDir, "Output folder (default: output/<sweep name>, also for --merge)");
  command->add_option("--set", options->overrides,
                      "Override a parameter of the sweep's scene, e.g. --set simulation.duration_s=300 (repeatable)");
  command->add_option("--shard", options->shard, "Run only slice i of N (1-based): runs with index = i-1 (mod N)");
  command->add_option("--threads", options->threads, "Runs at once (default: all cores)")->check(CLI::PositiveNumber);
  addForceOption(*command, options->force);
  command->add_option("--merge", options->mergeDirs, "Combine the output folders of shards into one sweep.csv")
      ->expected(1, -1);
  command->callback([options, &exitCode] {
    if (!options->mergeDirs.empty() && !options->sweepPath.empty())
      throw CLI::ValidationError("sweep", "give either a sweep file or --merge DIR..., not both");
    if (options->mergeDirs.empty() && options->sweepPath.empty())
      throw CLI::RequiredError("a sweep file (or --merge DIR...)");
    try {
      (void)parseShard(options->shard);
    } catch (const std::invalid_argument& error) {
      throw CLI::ValidationError(error.what());
    }
    exitCode = options->mergeDirs.empty() ? runSweepCommand(*options) : mergeCommand(*options);
  });
}

}  // namespace buoysim::app
