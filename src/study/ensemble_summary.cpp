#include "study/ensemble_summary.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "analysis/extreme_statistics.hpp"
#include "analysis/statistics.hpp"
#include "io/atomic_file.hpp"

namespace buoysim::study {

namespace {

constexpr double kUpperProbability = 0.9;

struct SeedRun {
  std::string runId;
  double seed = 0.0;
  double max_N = 0.0;
  double mostProbableMaximum_N = 0.0;  // the run's own Rayleigh MPM
};

struct Ensemble {
  std::vector<std::pair<std::string, std::string>> fixed;  // the other axes' values
  std::vector<SeedRun> runs;
};

nlohmann::json forceJson(double value_N) { return {{"N", value_N}, {"lbf", toPoundsForce(value_N)}}; }

nlohmann::json ensembleJson(const Ensemble& ensemble) {
  std::vector<double> maxima;
  nlohmann::json runs = nlohmann::json::array();
  double rayleighSum_N = 0.0;
  for (const SeedRun& run : ensemble.runs) {
    maxima.push_back(run.max_N);
    rayleighSum_N += run.mostProbableMaximum_N;
    runs.push_back({{"run_id", run.runId}, {"seed", run.seed}, {"max", forceJson(run.max_N)},
                    {"rayleigh_mpm", forceJson(run.mostProbableMaximum_N)}});
  }
  const GumbelFit fit = fitGumbelByMoments(maxima);
  nlohmann::json fixed = nlohmann::json::object();
  for (const auto& [key, value] : ensemble.fixed) fixed[key] = value;
  const double meanMax_N = maxima.empty() ? 0.0 : std::accumulate(maxima.begin(), maxima.end(), 0.0) / static_cast<double>(maxima.size());
  return {{"fixed", fixed},
          {"seeds", fit.samples},
          {"runs", runs},
          {"mean_max", forceJson(meanMax_N)},
          {"mean_rayleigh_mpm", forceJson(maxima.empty() ? 0.0 : rayleighSum_N / static_cast<double>(maxima.size()))},
          {"gumbel",
           {{"method", "moments: scale = s sqrt(6) / pi, location = mean - 0.5772 scale (s with n - 1)"},
            {"location", forceJson(fit.location)},
            {"scale", forceJson(fit.scale)},
            {"mpm", forceJson(fit.mostProbable())},
            {"p90", forceJson(fit.quantile(kUpperProbability))}}}};
}

std::string ensembleMarkdown(const std::string& sweepName, const nlohmann::json& ensembles) {
  std::string text = fmt::format("# Ensemble of sweep '{}'\n\nTop tension: the maximum of each seed's analysis "
                                 "window, and the Gumbel distribution fitted to them by moments (its mode is the most "
                                 "probable maximum of one window; P90 is exceeded by 10 % of windows).\n",
                                 sweepName);
  for (const nlohmann::json& ensemble : ensembles) {
    std::vector<std::string> fixed;
    for (const auto& [key, value] : ensemble.at("fixed").items())
      fixed.push_back(fmt::format("{} = {}", key, value.get<std::string>()));
    text += fmt::format("\n## {} seeds{}{}\n\n| run | seed | max (N) | max (lbf) | Rayleigh MPM (lbf) |\n|---|---|---|---|---|\n",
                        ensemble.at("seeds").get<int>(), fixed.empty() ? "" : ": ", fmt::join(fixed, "; "));
    for (const nlohmann::json& run : ensemble.at("runs"))
      text += fmt::format("| {} | {:g} | {:.1f} | {:.1f} | {:.1f} |\n", run.at("run_id").get<std::string>(),
                          run.at("seed").get<double>(), run.at("max").at("N").get<double>(),
                          run.at("max").at("lbf").get<double>(), run.at("rayleigh_mpm").at("lbf").get<double>());
    const nlohmann::json& gumbel = ensemble.at("gumbel");
    text += fmt::format("\nGumbel fit: location {:.1f} N, scale {:.1f} N; MPM {:.1f} N ({:.1f} lbf), 90 % value {:.1f} N "
                        "({:.1f} lbf). Mean of the maxima {:.1f} lbf.\n",
                        gumbel.at("location").at("N").get<double>(), gumbel.at("scale").at("N").get<double>(),
                        gumbel.at("mpm").at("N").get<double>(), gumbel.at("mpm").at("lbf").get<double>(),
                        gumbel.at("p90").at("N").get<double>(), gumbel.at("p90").at("lbf").get<double>(),
                        ensemble.at("mean_max").at("lbf").get<double>());
  }
  return text;
}

}  // namespace

std::optional<std::filesystem::path> writeEnsembleSummary(const CsvTable& table, const std::string& sweepName,
                                                          const std::filesystem::path& outputDir) {
  const std::vector<CsvColumn>& columns = table.columns();
  const auto seedColumn = std::find_if(columns.begin(), columns.end(), [](const CsvColumn& c) { return c.name == kSeedKeyPath; });
  if (seedColumn == columns.end()) return std::nullopt;
  const std::size_t seedIndex = static_cast<std::size_t>(seedColumn - columns.begin());
  // The sweep's axes sit between run_id and the statistics.
  const std::size_t firstAxis = table.columnIndex("run_id") + 1, pastAxes = table.columnIndex("top_tension_mean");
  const std::size_t maxIndex = table.columnIndex("top_tension_max");
  const std::size_t mpmIndex = table.columnIndex("top_tension_mpm");
  const std::size_t statusIndex = table.columnIndex("status");
  std::map<std::vector<std::string>, Ensemble> ensembles;  // by the other axes' cells, in their order
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    if (table.cell(r, statusIndex) != "completed" || table.cell(r, maxIndex).empty()) continue;
    std::vector<std::string> key;
    Ensemble fixed;
    for (std::size_t c = firstAxis; c < pastAxes; ++c) {
      if (c == seedIndex) continue;
      key.push_back(table.cell(r, c));
      fixed.fixed.emplace_back(columns[c].name, table.cell(r, c));
    }
    Ensemble& ensemble = ensembles.try_emplace(key, fixed).first->second;
    ensemble.runs.push_back({table.cell(r, table.columnIndex("run_id")), table.number(r, seedIndex),
                             table.number(r, maxIndex), table.number(r, mpmIndex)});
  }
  nlohmann::json list = nlohmann::json::array();
  for (const auto& [key, ensemble] : ensembles) list.push_back(ensembleJson(ensemble));
  const nlohmann::json summary = {{"sweep", sweepName}, {"seed_key", kSeedKeyPath}, {"ensembles", list}};
  const std::filesystem::path json = outputDir / "ensemble.json";
  writeFileAtomically(json, summary.dump(2) + "\n");
  writeFileAtomically(outputDir / "ensemble.md", ensembleMarkdown(sweepName, list));
  return json;
}

}  // namespace buoysim::study
