// A load test of `buoysim sweep`: 400 very short runs on 2 threads, through the real
// binary. Every run must leave complete, parseable outputs, sweep.csv must hold one full
// row per run, and the process's memory must not grow with the run count: its peak RSS
// (wait4, the sweep process alone) is compared with that of a 20-run sweep of the same runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../figures/sweep_fixture.hpp"
#include "plot/csv_table.hpp"
#include "process_runner.hpp"

namespace buoysim::app {
namespace {

namespace fs = std::filesystem;
using test::readFile;

constexpr double kDuration_s = 8.0;
constexpr double kOutputDt_s = 0.02;
constexpr std::size_t kRows = 401;  // kDuration_s / kOutputDt_s + 1 samples, t = 0 included
constexpr int kElements = 10;

// A currents x wave heights grid of short runs on the paper's system (the analysis window
// from 0, so that every sample counts in the statistics).
fs::path writeGridSweep(const fs::path& dir, int currents, int waveHeights) {
  fs::create_directories(dir);
  std::ostringstream body;
  body << "set:\n  simulation.duration_s: " << kDuration_s << "\n  simulation.output_dt_s: " << kOutputDt_s
       << "\n  simulation.analysis_start_s: 0\n  line.elements: " << kElements << "\nvary:\n  current.speed_m_s: [";
  for (int i = 0; i < currents; ++i) body << (i > 0 ? ", " : "") << 0.10 + 0.01 * i;
  body << "]\n  waves.height_m: [";
  for (int j = 0; j < waveHeights; ++j) body << (j > 0 ? ", " : "") << 0.50 + 0.02 * j;
  body << "]\n";
  return test::writeSweepFile(dir, body.str());
}

test::ProcessResult runSweep(const fs::path& sweepFile, const fs::path& outputDir) {
  return test::runProcess({test::buoysimExecutable(), "sweep", sweepFile.string(), "-o", outputDir.string(),
                           "--threads", "2"});
}

// What is wrong with a CSV of the time grid (header, units, kRows rows of finite numbers
// at k * output_dt, a complete last line); empty if nothing.
std::string timeGridProblem(const fs::path& file, std::size_t columns) {
  const std::string text = readFile(file);
  if (text.empty() || text.back() != '\n') return file.string() + ": missing or ends in a partial line";
  const CsvTable table = CsvTable::parse(text);  // throws on a malformed line
  if (table.columns().size() != columns || table.columns()[0].name != "time" || table.columns()[0].unit != "s")
    return file.string() + ": unexpected columns";
  if (table.rowCount() != kRows) return file.string() + ": " + std::to_string(table.rowCount()) + " rows";
  for (std::size_t r = 0; r < kRows; ++r) {
    if (std::abs(table.number(r, 0) - static_cast<double>(r) * kOutputDt_s) > 1e-9)
      return file.string() + ": row " + std::to_string(r) + " at t = " + table.cell(r, 0);
    for (std::size_t c = 0; c < columns; ++c)
      if (!std::isfinite(table.number(r, c))) return file.string() + ": row " + std::to_string(r) + " not finite";
  }
  return {};
}

TEST(SweepLoad, FourHundredShortRunsCompleteEveryOutputWithFlatMemory) {
  const fs::path dir = test::freshTestDirectory();
  constexpr int kCurrents = 20, kWaveHeights = 20;
  constexpr std::size_t kRuns = kCurrents * kWaveHeights;
  const test::ProcessResult small = runSweep(writeGridSweep(dir / "small", 4, 5), dir / "small" / "out");
  ASSERT_EQ(small.exitCode, 0) << small.err;
  const fs::path out = dir / "large" / "out";
  const test::ProcessResult large = runSweep(writeGridSweep(dir / "large", kCurrents, kWaveHeights), out);
  ASSERT_EQ(large.exitCode, 0) << large.err;
  EXPECT_NE(large.out.find("400 of 400 runs (shard 1/1), 0 failed"), std::string::npos) << large.out;

  // sweep.csv: one row per run in run order, every statistic present, all completed.
  const CsvTable sweep = CsvTable::read(out / "sweep.csv");
  ASSERT_EQ(sweep.rowCount(), kRuns);
  const std::size_t status = sweep.columnIndex("status"), meanColumn = sweep.columnIndex("top_tension_mean");
  std::vector<std::string> problems;
  for (std::size_t r = 0; r < kRuns; ++r) {
    const std::string row = "sweep.csv row " + std::to_string(r) + ": ";
    if (sweep.number(r, 0) != static_cast<double>(r)) problems.push_back(row + "run " + sweep.cell(r, 0));
    if (sweep.cell(r, status) != "completed") problems.push_back(row + sweep.cell(r, status));
    for (std::size_t c = 2; c < status; ++c)
      if (!std::isfinite(sweep.number(r, c))) problems.push_back(row + "no " + sweep.columns()[c].name);  // empty: NaN
  }

  // Every run's folder: both CSVs on the whole grid, a completed summary whose statistic is
  // the one in sweep.csv; no temporary file anywhere.
  std::size_t runFolders = 0;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(out)) {
    if (entry.path().filename().string().find(".tmp-") != std::string::npos)
      problems.push_back("left behind: " + entry.path().string());
    if (entry.is_directory() && entry.path().parent_path() == out / "runs") ++runFolders;
  }
  EXPECT_EQ(runFolders, kRuns);
  for (std::size_t r = 0; r < kRuns && problems.size() < 20; ++r) {
    const fs::path run = out / "runs" / sweep.cell(r, 1);
    for (const std::string& problem : {timeGridProblem(run / "timeseries.csv", 8),
                                       timeGridProblem(run / "nodes.csv", 1 + 3 * (kElements + 1))})
      if (!problem.empty()) problems.push_back(problem);
    const nlohmann::json summary = nlohmann::json::parse(readFile(run / "summary.json"));
    if (summary["run"]["status"] != "completed" || summary["run"]["end_time_s"] != kDuration_s ||
        summary["top_tension"]["samples"] != kRows)
      problems.push_back(run.string() + "/summary.json: " + summary["run"].dump());
    else if (summary["top_tension"]["mean_N"].get<double>() != sweep.number(r, meanColumn))
      problems.push_back(run.string() + ": summary.json's mean top tension is not sweep.csv's");
  }
  for (std::size_t p = 0; p < std::min<std::size_t>(problems.size(), 20); ++p) ADD_FAILURE() << problems[p];

  // Flat memory: the 380 extra runs may cost what the sweep holds per run by design (its
  // scene, its outcome, its row of sweep.csv: ~3 kB), not a run's traces. Keeping every
  // run's RunAnalysis (~40 B per sample with the vectors' slack) cost 15-17 kB per run here;
  // without it, 1.3-3.6 kB.
  RecordProperty("peak_rss_20_runs_kB", std::to_string(small.peakRss_kB));
  RecordProperty("peak_rss_400_runs_kB", std::to_string(large.peakRss_kB));
  ASSERT_GT(small.peakRss_kB, 0);
  const double growthPerRun_kB =
      static_cast<double>(large.peakRss_kB - small.peakRss_kB) / static_cast<double>(kRuns - 20);
  EXPECT_LT(growthPerRun_kB, 8.0) << "peak RSS " << small.peakRss_kB << " kB for 20 runs, " << large.peakRss_kB
                                  << " kB for " << kRuns;
  if (!HasFailure()) fs::remove_all(dir);  // ~60 MB of runs; kept when something failed
}

}  // namespace
}  // namespace buoysim::app
