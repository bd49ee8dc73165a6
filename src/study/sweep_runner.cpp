#include "study/sweep_runner.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <map>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "study/ensemble_summary.hpp"
#include "io/atomic_file.hpp"
#include "plot/units.hpp"

namespace buoysim::study {

namespace {

constexpr const char* kTableName = "sweep.csv";
constexpr const char* kManifestName = "sweep_shard.json";

std::size_t parseCount(std::string_view text, const std::string& whole) {
  std::size_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty())
    throw std::invalid_argument(fmt::format("--shard {}: expected i/N with whole numbers, e.g. 2/8", whole));
  return value;
}

nlohmann::json manifest(const std::string& sweepName, std::size_t runCount, const std::vector<std::size_t>& runs) {
  return {{"sweep", sweepName}, {"run_count", runCount}, {"runs", runs}};
}

nlohmann::json readManifest(const std::filesystem::path& directory) {
  std::ifstream in(directory / kManifestName);
  if (!in) throw std::runtime_error(fmt::format("{}: no {} (is this a sweep's output folder?)", directory.string(),
                                                kManifestName));
  return nlohmann::json::parse(in);
}

std::string formatted(double value) { return CsvTable::formatNumber(value); }

}  // namespace

Shard parseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) throw std::invalid_argument(fmt::format("--shard {}: expected i/N, e.g. 2/8", text));
  Shard shard;
  const std::size_t oneBased = parseCount(std::string_view(text).substr(0, slash), text);
  shard.count = parseCount(std::string_view(text).substr(slash + 1), text);
  if (shard.count == 0 || oneBased == 0 || oneBased > shard.count)
    throw std::invalid_argument(fmt::format("--shard {}: need 1 <= i <= N", text));
  shard.index = oneBased - 1;
  return shard;
}

CsvTable sweepTable(const SweepDef& sweep, const std::vector<const SweepRun*>& runs,
                    const std::vector<RunOutcome>& outcomes) {
  std::vector<CsvColumn> columns = {{"run", "-"}, {"run_id", "-"}};
  for (const SweepAxis& axis : sweep.axes) columns.push_back({axis.keyPath, unitOfKeyPath(axis.keyPath)});
  for (const char* unit : {"N", "lbf"})
    for (const char* statistic : {"mean", "max", "min", "std"})
      columns.push_back({fmt::format("top_tension_{}", statistic), unit});
  columns.push_back({"top_tension_tz", "s"});
  columns.push_back({"top_tension_mpm", "N"});
  columns.push_back({"top_tension_mpm", "lbf"});
  columns.push_back({"anchor_tension_mean", "N"});
  columns.push_back({"max_utilisation", "-"});
  columns.push_back({"status", "-"});
  // The lbf columns repeat the N names; the units line tells them apart, but a reader
  // looking columns up by name needs them distinct.
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c].unit == "lbf") columns[c].name += "_lbf";
  CsvTable table(std::move(columns));

  for (std::size_t r = 0; r < runs.size(); ++r) {
    const SweepRun& run = *runs[r];
    const RunOutcome& outcome = outcomes[r];
    std::vector<std::string> cells = {std::to_string(run.index), run.id};
    for (double value : run.values) cells.push_back(formatted(value));
    const RunningStatistics& top = outcome.top_N;
    const bool hasSamples = top.count() > 0;
    const auto statistic = [&](double value_N, bool inLbf) {
      return hasSamples ? formatted(inLbf ? lbfFromNewtons(value_N) : value_N) : std::string();
    };
    for (bool inLbf : {false, true}) {
      cells.push_back(statistic(top.mean(), inLbf));
      cells.push_back(statistic(top.max(), inLbf));
      cells.push_back(statistic(top.min(), inLbf));
      cells.push_back(statistic(top.standardDeviation(), inLbf));
    }
    cells.push_back(hasSamples ? formatted(outcome.zeroUpcrossingPeriod_s) : std::string());
    cells.push_back(statistic(outcome.mostProbableMaximum_N, false));
    cells.push_back(statistic(outcome.mostProbableMaximum_N, true));
    cells.push_back(outcome.anchor_N.count() > 0 ? formatted(outcome.anchor_N.mean()) : std::string());
    cells.push_back(formatted(outcome.maxUtilisation));
    cells.push_back(toString(outcome.status));
    table.addRow(std::move(cells));
  }
  return table;
}

SweepResult runSweep(const SweepDef& sweep, const std::filesystem::path& outputDir, Shard shard, unsigned threads,
                     const RunControl& control) {
  const bool writes = !outputDir.empty();
  SweepResult result;
  std::vector<RunJob> jobs;
  std::vector<std::size_t> indices;
  for (const SweepRun& run : sweep.runs) {
    if (!shard.contains(run.index)) continue;
    result.runs.push_back(&run);
    indices.push_back(run.index);
    // The table needs the statistics only; analyses would grow the memory with every run.
    jobs.push_back({&run.scene, sweep.scenePath, writes ? outputDir / "runs" / run.id : std::filesystem::path(),
                    /*keepAnalysis=*/false});
  }
  const std::string label =
      shard.count > 1 ? fmt::format("sweep {} ({}/{})", sweep.name, shard.index + 1, shard.count) : "sweep " + sweep.name;
  result.outcomes = runInParallel(jobs, threads, control, label);
  result.rows = sweepTable(sweep, result.runs, result.outcomes);
  if (!writes) return result;
  result.table = outputDir / kTableName;
  result.rows.writeAtomically(result.table);
  result.ensemble = writeEnsembleSummary(result.rows, sweep.name, outputDir);
  writeFileAtomically(outputDir / kManifestName, manifest(sweep.name, sweep.runs.size(), indices).dump(2) + "\n");
  return result;
}

std::filesystem::path mergeSweepShards(const std::vector<std::filesystem::path>& shardDirs,
                                       const std::filesystem::path& requestedOutputDir) {
  if (shardDirs.empty()) throw std::runtime_error("--merge needs at least one shard folder");
  const std::filesystem::path outputDir =
      requestedOutputDir.empty()
          ? std::filesystem::path("output") / readManifest(shardDirs.front()).at("sweep").get<std::string>()
          : requestedOutputDir;
  std::string sweepName;
  std::size_t runCount = 0;
  std::vector<CsvColumn> columns;
  std::map<std::size_t, std::vector<std::string>> rows;  // by run index: the merged order
  std::vector<std::size_t> allRuns;
  for (const std::filesystem::path& directory : shardDirs) {
    const nlohmann::json shardManifest = readManifest(directory);
    const CsvTable table = CsvTable::read(directory / kTableName);
    if (columns.empty()) {
      sweepName = shardManifest.at("sweep").get<std::string>();
      runCount = shardManifest.at("run_count").get<std::size_t>();
      columns = table.columns();
    } else if (shardManifest.at("sweep").get<std::string>() != sweepName ||
               shardManifest.at("run_count").get<std::size_t>() != runCount) {
      throw std::runtime_error(fmt::format("{}: a shard of another sweep (expected '{}' with {} runs)",
                                           directory.string(), sweepName, runCount));
    } else if (table.columns().size() != columns.size() ||
               !std::equal(columns.begin(), columns.end(), table.columns().begin(), [](const auto& a, const auto& b) {
                 return a.name == b.name && a.unit == b.unit;
               })) {
      throw std::runtime_error(fmt::format("{}: its sweep.csv has other columns", directory.string()));
    }
    const std::size_t runColumn = table.columnIndex("run");
    const std::size_t idColumn = table.columnIndex("run_id");
    for (std::size_t r = 0; r < table.rowCount(); ++r) {
      const auto index = static_cast<std::size_t>(table.number(r, runColumn));
      std::vector<std::string> cells;
      for (std::size_t c = 0; c < columns.size(); ++c) cells.push_back(table.cell(r, c));
      if (!rows.emplace(index, std::move(cells)).second)
        throw std::runtime_error(fmt::format("{}: run {} is in two shards", directory.string(), index));
      const std::filesystem::path runDir = directory / "runs" / table.cell(r, idColumn);
      if (std::filesystem::exists(runDir) &&
          std::filesystem::weakly_canonical(directory) != std::filesystem::weakly_canonical(outputDir)) {
        std::filesystem::create_directories(outputDir / "runs");
        std::filesystem::copy(runDir, outputDir / "runs" / table.cell(r, idColumn),
                              std::filesystem::copy_options::recursive |
                                  std::filesystem::copy_options::overwrite_existing);
      }
      allRuns.push_back(index);
    }
  }
  std::vector<std::size_t> missing;
  for (std::size_t index = 0; index < runCount; ++index)
    if (!rows.contains(index)) missing.push_back(index);
  if (!missing.empty())
    throw std::runtime_error(fmt::format("the shards leave out {} of {} runs (first missing: run {})", missing.size(),
                                         runCount, missing.front()));
  CsvTable merged(columns);
  for (auto& [index, cells] : rows) merged.addRow(std::move(cells));
  const std::filesystem::path table = outputDir / kTableName;
  merged.writeAtomically(table);
  writeEnsembleSummary(merged, sweepName, outputDir);
  std::sort(allRuns.begin(), allRuns.end());
  writeFileAtomically(outputDir / kManifestName, manifest(sweepName, runCount, allRuns).dump(2) + "\n");
  return table;
}

}  // namespace buoysim::study
