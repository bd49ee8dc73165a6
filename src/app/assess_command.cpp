// `buoysim assess FILE.assess.yaml [-o DIR] [--threads K] [--set key=value] [--pdf] [--force]`:
// every condition and design storm x seed run on all cores with one progress bar, each
// finished run kept in DIR/assessment_cache/ (Ctrl-C, then the same command resumes), then the
// checks, and report.html (verdicts first), assessment.json (and report.pdf) written.
// `--shard i/N` runs a slice of the runs into its folder's cache only; `--merge DIR...` gathers
// the shards' caches into the output folder and writes the report from them.
#include <fmt/core.h>

#include <chrono>
#include <memory>

#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "app/scene_options.hpp"
#include "console/progress_bar.hpp"
#include "study/assessment/assessment_file.hpp"
#include "study/assessment/assessment_outputs.hpp"
#include "study/assessment/assessment_runs.hpp"
#include "study/assessment/assessment_verdicts.hpp"
#include "study/output_folder.hpp"
#include "study/sweep_runner.hpp"

namespace buoysim::app {

namespace {

struct AssessOptions {
  std::string path;
  std::vector<std::string> overrides;
  std::string outputDir;
  unsigned threads = 0;
  std::string shard = "1/1";
  std::vector<std::string> mergeDirs;
  bool pdf = false;
  bool noVideo = false;
  bool force = false;
};

int runAssess(const AssessOptions& options) {
  const study::Shard shard = study::parseShard(options.shard);
  const study::Assessment assessment = study::loadAssessment(options.path, options.overrides);
  const std::filesystem::path outputDir = options.outputDir.empty() ? study::defaultAssessmentOutputDir(assessment)
                                                                    : std::filesystem::path(options.outputDir);
  study::claimOutputDir(outputDir, options.force, study::kAssessmentOutputNames);
  if (!options.mergeDirs.empty()) {
    study::mergeAssessmentShards({options.mergeDirs.begin(), options.mergeDirs.end()}, outputDir);
    const std::vector<std::string> missing = study::uncachedRuns(assessment, outputDir);
    if (!missing.empty()) {
      fmt::print(stderr, "buoysim: error: {} of {} runs are in none of the merged folders (the first: {}); run their "
                         "shards first\n",
                 missing.size(), assessment.runs.size(), missing.front());
      return kExitRuntimeFailure;
    }
  }
  installInterruptHandlers();
  console::ProgressBar progress;
  const auto started = std::chrono::steady_clock::now();
  const study::AssessmentRuns runs =
      study::runAssessment(assessment, outputDir, options.threads, signalRunControl(&progress), shard);
  const double runs_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const std::filesystem::path cache = outputDir / study::kAssessmentCacheFolder;
  if (runs.fromCache > 0)
    fmt::print(stderr, "buoysim: note: {} of {} runs read back from {}\n", runs.fromCache, assessment.runs.size(),
               cache.string());
  const auto [shardRuns, unfinished, failures] = study::unfinishedRuns(assessment, runs);
  for (const std::string& failure : failures) fmt::print(stderr, "{}\n", failure);
  if (interruptRequested() || runs.interrupted) {
    fmt::print(stderr, "buoysim: assessment '{}' stopped with {} of {} runs finished; {} keeps them: the same command "
                       "resumes\n",
               assessment.name, shardRuns - unfinished, shardRuns, cache.string());
    return interruptRequested() ? interruptExitCode() : kExitRuntimeFailure;
  }
  if (unfinished > 0) {
    fmt::print(stderr, "buoysim: error: {} of {} runs failed: no verdicts without them\n", unfinished, shardRuns);
    return kExitRuntimeFailure;
  }
  if (shard.count > 1) {
    fmt::print("assessment '{}', shard {}: {} of {} runs ({} from the cache) in {:.1f} s, kept in {}; merge the "
               "shards' folders with --merge for the report\n",
               assessment.name, options.shard, shardRuns, assessment.runs.size(), runs.fromCache, runs_s, cache.string());
    return kExitOk;
  }
  const std::optional<study::AssessmentOutputs> outputs = study::writeAssessmentOutputs(
      assessment, runs, outputDir, {.video = !options.noVideo, .pdf = options.pdf}, signalRunControl(&progress));
  if (!outputs) return interruptExitCode();
  const std::vector<study::AssessmentCheck>& checks = outputs->checks;
  std::size_t failed = 0;
  for (const study::AssessmentCheck& check : checks) {
    failed += check.governing.verdict.pass ? 0 : 1;
    fmt::print("  {:<34} {}  {}\n", check.title, check.governing.verdict.pass ? "pass" : "FAIL", check.criterion);
  }
  fmt::print("assessment '{}': {} of {} checks pass; {} runs ({} from the cache) in {:.1f} s, report in {:.2f} s\n"
             "wrote {}\nwrote {}\n",
             assessment.name, checks.size() - failed, checks.size(), assessment.runs.size(), runs.fromCache, runs_s,
             outputs->report_s, outputs->report.string(), outputs->verdicts.string());
  if (outputs->pdf) fmt::print("wrote {}\n", outputs->pdf->string());
  return kExitOk;
}

}  // namespace

void addAssessCommand(CLI::App& app, int& exitCode) {
  auto options = std::make_shared<AssessOptions>();
  CLI::App* command = app.add_subcommand(
      "assess", "Assess a mooring (an assessment file): its checks over the site's conditions and design storms, in "
                "parallel and resumable, into report.html and assessment.json");
  command->add_option("assessment", options->path, "Assessment file (YAML), e.g. scenes/harbour_entrance.assess.yaml")
      ->required();
  command->add_option("-o,--output", options->outputDir, "Output folder (default: output/<assessment name>)");
  command->add_option("--set", options->overrides,
                      "Override a parameter of the assessment's scene, e.g. --set simulation.duration_s=300 "
                      "(repeatable)");
  command->add_option("--threads", options->threads, "Runs at once (default: all cores)")->check(CLI::PositiveNumber);
  command->add_option("--shard", options->shard,
                      "Run only slice i of N (1-based: runs with index = i-1 mod N) into the folder's cache, no report");
  command->add_option("--merge", options->mergeDirs,
                      "Merge the caches of the shards' folders into the output folder, then write the report")
      ->expected(1, -1);
  command->add_flag("--pdf", options->pdf, "Also print report.pdf with headless Chromium");
  command->add_flag("--no-video", options->noVideo,
                    "Embed no video of the design storm (by default its seed of the largest tension is drawn)");
  addForceOption(*command, options->force);
  command->callback([options, &exitCode] {
    try {
      (void)study::parseShard(options->shard);
    } catch (const std::invalid_argument& error) {
      throw CLI::ValidationError(error.what());
    }
    if (!options->mergeDirs.empty() && options->shard != "1/1")
      throw CLI::ValidationError("assess", "give either --shard i/N or --merge DIR..., not both");
    exitCode = runAssess(*options);
  });
}

}  // namespace buoysim::app
