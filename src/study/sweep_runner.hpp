// Running a sweep (all of it, or one shard of a job array) and its combined table:
//
//   <out>/runs/<run-id>/   timeseries.csv, nodes.csv, summary.json of each run
//   <out>/sweep.csv        one row per run, ordered by run index
//   <out>/sweep_shard.json which runs of how many this folder holds (for --merge)
//   <out>/ensemble.json, ensemble.md   for a sweep over waves.seed (study/ensemble_summary.hpp)
//
// Shard i of N (1-based) runs the runs with index = i - 1 (mod N). Merging the folders of
// all N shards gives a sweep.csv byte-identical to the unsharded one.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "study/parallel_runs.hpp"
#include "study/run_control.hpp"
#include "study/sweep_file.hpp"
#include "plot/csv_table.hpp"

namespace buoysim::study {

struct Shard {
  std::size_t index = 0;  // 0-based
  std::size_t count = 1;
  bool contains(std::size_t runIndex) const { return runIndex % count == index; }
};
// "i/N" with 1 <= i <= N; throws std::invalid_argument naming the problem.
Shard parseShard(const std::string& text);

struct SweepResult {
  std::vector<const SweepRun*> runs;  // the shard's runs, in index order
  std::vector<RunOutcome> outcomes;   // one per run, without its RunAnalysis
  std::filesystem::path table;        // sweep.csv (none without an output folder)
  CsvTable rows;                      // what sweep.csv holds
  std::optional<std::filesystem::path> ensemble;  // ensemble.json, for a sweep over waves.seed
};

// Runs the shard's runs of sweep on threads (0 = all cores) into outputDir, control as
// runInParallel's (its progress labelled "sweep <name>", with the shard). An empty outputDir
// writes no file: the table is only returned (Python's sweep without output_dir).
SweepResult runSweep(const SweepDef& sweep, const std::filesystem::path& outputDir, Shard shard,
                     unsigned threads, const RunControl& control);

// The rows of sweep.csv for these runs: run, run_id, the varied values, top tension
// mean/max/min/std in N then lbf, its T_z and Rayleigh MPM (N, lbf), mean anchor tension,
// max utilisation, status.
CsvTable sweepTable(const SweepDef& sweep, const std::vector<const SweepRun*>& runs,
                    const std::vector<RunOutcome>& outcomes);

// Combines shard folders into outputDir (sweep.csv, the runs' folders, sweep_shard.json);
// an empty outputDir means output/<sweep name>. Returns the path of sweep.csv.
// Throws std::runtime_error if the shards are of different sweeps, overlap or leave runs out.
std::filesystem::path mergeSweepShards(const std::vector<std::filesystem::path>& shardDirs,
                                       const std::filesystem::path& outputDir);

}  // namespace buoysim::study
