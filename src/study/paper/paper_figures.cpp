#include "study/paper/paper_figures.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "study/paper/paper_reference.hpp"
#include "study/parallel_runs.hpp"
#include "study/run_figures.hpp"
#include "study/sweep_runner.hpp"
#include "core/sea/current_profile.hpp"
#include "core/model/model.hpp"
#include "plot/comparison_table.hpp"
#include "plot/profile_figure.hpp"
#include "plot/sensitivity_figure.hpp"
#include "plot/units.hpp"
#include "scene/scene_loader.hpp"

namespace buoysim::study {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A sweep of the paper with its runs' outcomes, once the pool has run them.
struct PaperSweep {
  SweepDef def;
  std::vector<RunOutcome> outcomes;  // one per def.runs entry

  // The outcome of the run whose first varied value is value.
  const RunOutcome* at(double value) const {
    for (std::size_t r = 0; r < def.runs.size(); ++r)
      if (std::abs(def.runs[r].values.front() - value) < 1.0e-9) return &outcomes[r];
    return nullptr;
  }
};

bool usable(const RunOutcome* outcome) {
  return outcome != nullptr && outcome->status == RunStatus::Completed && outcome->top_N.count() > 0;
}

struct Table1Run {
  const PaperTable1Case* reference = nullptr;
  SceneDef scene;
  RunOutcome outcome;
  // The same case in JONSWAP seas of H_s = the paper's H, T_p = 10 s, one run per seed.
  std::vector<SceneDef> irregularScenes;
  std::vector<RunOutcome> irregularOutcomes;
};

constexpr double kIrregularPeakPeriod_s = 10.0;

// The mean over the completed seeds of each statistic (mean, max, min, std); NaN without one.
std::array<double, 4> meanOverSeeds(const std::vector<RunOutcome>& outcomes) {
  std::array<double, 4> sum = {0.0, 0.0, 0.0, 0.0};
  int count = 0;
  for (const RunOutcome& outcome : outcomes) {
    if (!usable(&outcome)) continue;
    const RunningStatistics& top = outcome.top_N;
    sum[0] += top.mean(), sum[1] += top.max(), sum[2] += top.min(), sum[3] += top.standardDeviation();
    ++count;
  }
  for (double& value : sum) value = count > 0 ? lbfFromNewtons(value / count) : kNaN;
  return sum;
}

FigureOutput figureOutput(const std::filesystem::path& directory, std::string name) {
  FigureOutput output;
  output.directory = directory;
  output.name = std::move(name);
  return output;
}


std::string wavesText(const SceneDef& scene) {
  return fmt::format("T = {:g} s, {} elements", scene.model.waves.period_s, scene.model.line.elements);
}

std::string windowText(const SceneDef& scene) {
  return fmt::format("statistics over t = {:g}-{:g} s", scene.simulation.analysis_start_s,
                     scene.simulation.duration_s);
}

FigureFiles writeProfiles(const PaperSweep& sweep, const std::filesystem::path& directory) {
  const SceneDef& first = sweep.def.runs.front().scene;
  ProfileFamilyFigure figure;
  figure.title = fmt::format("Fig. 6: mean rope profiles, H = {:g} m, {}; mean over t = {:g}-{:g} s",
                             first.model.waves.height_m, wavesText(first), first.simulation.analysis_start_s,
                             first.simulation.duration_s);
  figure.waterDepth_m = first.model.water.depth_m;
  std::vector<ProfilePlane> planes;
  for (std::size_t r = 0; r < sweep.def.runs.size(); ++r) {
    const RunOutcome& outcome = sweep.outcomes[r];
    if (!outcome.analysis || outcome.analysis->windowSampleCount() == 0) continue;
    const SweepRun& run = sweep.def.runs[r];
    const Model model(run.scene.model);
    const PlaneProfile profile = outcome.analysis->planeProfile();
    planes.push_back(profile.plane);
    figure.series.push_back(meanProfileSeries(
        fmt::format("U = {:.2f} m/s", model.ocean.current().surfaceSpeed_m_s()), model, profile, true));
  }
  figure.horizontal = profileHorizontalOf(planes);
  return writeProfileFamilyFigure(figureOutput(directory, "fig6_profiles"), figure);
}

// Fig. 7 or 8: ours from the sweep, the paper's Table 2 values whose other parameter
// matches (a current series at the sweep's wave height, or the reverse).
FigureFiles writeSensitivity(const PaperSweep& sweep, bool overCurrent, const std::filesystem::path& directory) {
  const SceneDef& first = sweep.def.runs.front().scene;
  SensitivityFigure figure;
  // Strings are moved in whole: assigning short literals trips a false -Wrestrict in GCC 12.
  if (overCurrent) {
    figure.title = fmt::format("Fig. 7: top tension against current, H = {:g} m, {}; {}", first.model.waves.height_m,
                               wavesText(first), windowText(first));
    figure.parameterLabel = std::string("Current speed U (m/s)");
    figure.parameterColumn = std::string("current_m_s");
    figure.parameterUnit = std::string("m/s");
  } else {
    figure.title = fmt::format("Fig. 8: top tension against wave height, U = {:.2f} m/s, {}; {}",
                               CurrentProfile(first.model.current, first.model.water.depth_m).surfaceSpeed_m_s(),
                               wavesText(first), windowText(first));
    figure.parameterLabel = std::string("Wave height H (m)");
    figure.parameterColumn = std::string("wave_height_m");
    figure.parameterUnit = std::string("m");
  }
  for (std::size_t r = 0; r < sweep.def.runs.size(); ++r) {
    const RunOutcome& outcome = sweep.outcomes[r];
    const bool ok = usable(&outcome);
    figure.parameter.push_back(sweep.def.runs[r].values.front());
    figure.mean_N.push_back(ok ? outcome.top_N.mean() : kNaN);
    figure.max_N.push_back(ok ? outcome.top_N.max() : kNaN);
    figure.min_N.push_back(ok ? outcome.top_N.min() : kNaN);
    figure.std_N.push_back(ok ? outcome.top_N.standardDeviation() : kNaN);
  }
  for (const PaperTable2Value& value : paperTable2()) {
    const bool inSeries = overCurrent ? value.caseNumber <= 5 : value.caseNumber >= 6;
    if (!inSeries) continue;
    figure.reference.push_back({overCurrent ? value.current_m_s : value.waveHeight_m, value.statistic,
                                value.value_lbf});
  }
  return writeSensitivityFigure(figureOutput(directory, overCurrent ? "fig7_current" : "fig8_waveheight"), figure);
}

void addStatisticRows(ComparisonTable& table, const std::string& caseLabel, const RunOutcome* outcome,
                      const std::string& suffix, std::array<double, 4> paper_lbf,
                      std::array<double, 4> irregular_lbf = {kNaN, kNaN, kNaN, kNaN}) {
  const bool ok = usable(outcome);
  const std::array<std::pair<const char*, double>, 4> ours = {{
      {"mean", ok ? outcome->top_N.mean() : kNaN},
      {"max", ok ? outcome->top_N.max() : kNaN},
      {"min", ok ? outcome->top_N.min() : kNaN},
      {"std", ok ? outcome->top_N.standardDeviation() : kNaN},
  }};
  for (std::size_t q = 0; q < ours.size(); ++q)
    table.rows.push_back({caseLabel, fmt::format("{} tension{}", ours[q].first, suffix), lbfFromNewtons(ours[q].second),
                          paper_lbf[q], irregular_lbf[q]});
}

ComparisonFiles writeTable1(const std::vector<Table1Run>& runs, const std::filesystem::path& directory) {
  ComparisonTable table;
  table.title = "Table 1: tension at the buoy, ours against the paper's simulation and the field trials";
  const std::size_t seeds = runs.empty() ? 0 : runs.front().irregularScenes.size();
  if (seeds > 0) {
    table.alternativeLabel = "Ours, irregular";
    table.alternativeColumn = "ours_irregular";
    table.alternativeNote = fmt::format("JONSWAP seas (gamma 3.3, long-crested) with H_s = the paper's H and T_p = {:g} s, "
                                        "200 components; each statistic averaged over {} seeds.",
                                        kIrregularPeakPeriod_s, seeds);
  }
  for (const Table1Run& run : runs) {
    const std::array<double, 4> irregular = meanOverSeeds(run.irregularOutcomes);
    const PaperTable1Case& paper = *run.reference;
    const std::string label = fmt::format("Table 1 case {}: H = {:g} m, U = {:.2f} m/s", paper.caseNumber,
                                          paper.waveHeight_m, paper.current_m_s);
    addStatisticRows(table, label, &run.outcome, " (paper: simulation)",
                     {paper.simMean_lbf, paper.simMax_lbf, paper.simMin_lbf, paper.simStd_lbf}, irregular);
    addStatisticRows(table, label, &run.outcome, " (paper: field)",
                     {paper.fieldMean_lbf, paper.fieldMax_lbf, paper.fieldMin_lbf, paper.fieldStd_lbf}, irregular);
  }
  return writeComparisonTable(directory, "table1", table);
}

ComparisonFiles writeTable2(const PaperSweep& current, const PaperSweep& height, const std::filesystem::path& directory) {
  ComparisonTable table;
  table.title = "Table 2: tension at the buoy, ours against the paper's simulations (legible values)";
  for (int caseNumber = 1; caseNumber <= 9; ++caseNumber) {
    std::array<double, 4> paper = {kNaN, kNaN, kNaN, kNaN};  // mean, max, min, std
    double waveHeight_m = 0.0;
    double current_m_s = 0.0;
    for (const PaperTable2Value& value : paperTable2()) {
      if (value.caseNumber != caseNumber) continue;
      waveHeight_m = value.waveHeight_m;
      current_m_s = value.current_m_s;
      paper[static_cast<std::size_t>(value.statistic)] = value.value_lbf;
    }
    const RunOutcome* ours = caseNumber <= 5 ? current.at(current_m_s) : height.at(waveHeight_m);
    addStatisticRows(table, fmt::format("Table 2 case {}: H = {:g} m, U = {:.2f} m/s", caseNumber, waveHeight_m,
                                        current_m_s),
                     ours, "", paper);
  }
  return writeComparisonTable(directory, "table2", table);
}

void append(std::vector<std::filesystem::path>& images, const FigureFiles& files) {
  images.insert(images.end(), files.images.begin(), files.images.end());
}

}  // namespace

PaperFiguresResult writePaperFigures(const PaperFiguresOptions& options) {
  std::array<PaperSweep, 3> sweeps;
  const std::array<const char*, 3> sweepFiles = {"fig6_profiles.sweep.yaml", "fig7_current.sweep.yaml",
                                                 "fig8_waveheight.sweep.yaml"};
  for (std::size_t s = 0; s < sweeps.size(); ++s)
    sweeps[s].def = loadSweep((options.scenesDir / sweepFiles[s]).string(), options.overrides, options.scenePath);
  std::vector<Table1Run> table1;
  for (const PaperTable1Case& paper : paperTable1()) {
    // The paper's own scene for the case, or the one given (its H and U set to the case's).
    const std::string path = options.scenePath.empty() ? (options.scenesDir / paper.scene).string() : options.scenePath;
    std::vector<std::string> overrides = options.overrides;
    if (!options.scenePath.empty()) {
      overrides.push_back(fmt::format("waves.height_m={:g}", paper.waveHeight_m));
      overrides.push_back(fmt::format("current.speed_m_s={:g}", paper.current_m_s));
      overrides.push_back(fmt::format("name={}", std::filesystem::path(paper.scene).stem().string()));
    }
    Table1Run run{&paper, loadScene(path, overrides), {}, {}, {}};
    for (int seed = 1; seed <= options.irregularSeeds; ++seed) {
      std::vector<std::string> seaOverrides = overrides;
      seaOverrides.push_back(fmt::format("waves={{type: jonswap, height_m: {}, period_s: {}, seed: {}}}",
                                         paper.waveHeight_m, kIrregularPeakPeriod_s, seed));
      run.irregularScenes.push_back(loadScene(path, seaOverrides));
      run.irregularScenes.back().name += fmt::format("_jonswap_seed{}", seed);
    }
    table1.push_back(std::move(run));
  }

  // One pool over every run, so that the cores stay busy across the sweeps' boundaries.
  // The runs keep their analyses (Fig. 6 draws their mean profiles): 21 runs, a few MB.
  std::vector<RunJob> jobs;
  for (const PaperSweep& sweep : sweeps)
    for (const SweepRun& run : sweep.def.runs)
      jobs.push_back({&run.scene, sweep.def.scenePath, options.outputDir / sweep.def.name / "runs" / run.id, true});
  for (const Table1Run& run : table1)
    jobs.push_back({&run.scene, options.scenePath.empty() ? (options.scenesDir / run.reference->scene).string() : options.scenePath,
                    options.outputDir / "table1" / run.scene.name, true});
  for (const Table1Run& run : table1)
    for (const SceneDef& scene : run.irregularScenes)
      jobs.push_back({&scene, options.scenePath.empty() ? (options.scenesDir / run.reference->scene).string() : options.scenePath,
                      options.outputDir / "table1" / scene.name, false});
  std::vector<RunOutcome> outcomes = runInParallel(jobs, options.threads, options.control, "paper runs");

  PaperFiguresResult result;
  result.runCount = outcomes.size();
  std::size_t next = 0;
  for (PaperSweep& sweep : sweeps) {
    for (std::size_t r = 0; r < sweep.def.runs.size(); ++r) sweep.outcomes.push_back(std::move(outcomes[next++]));
    std::vector<const SweepRun*> runs;
    for (const SweepRun& run : sweep.def.runs) runs.push_back(&run);
    sweepTable(sweep.def, runs, sweep.outcomes).writeAtomically(options.outputDir / sweep.def.name / "sweep.csv");
  }
  for (Table1Run& run : table1) run.outcome = std::move(outcomes[next++]);
  for (Table1Run& run : table1)
    for (std::size_t seed = 0; seed < run.irregularScenes.size(); ++seed)
      run.irregularOutcomes.push_back(std::move(outcomes[next++]));
  for (const PaperSweep& sweep : sweeps)
    for (const RunOutcome& outcome : sweep.outcomes) result.failedRuns += outcome.status == RunStatus::Completed ? 0 : 1;
  for (const Table1Run& run : table1) {
    result.failedRuns += run.outcome.status == RunStatus::Completed ? 0 : 1;
    for (const RunOutcome& outcome : run.irregularOutcomes) result.failedRuns += outcome.status == RunStatus::Completed ? 0 : 1;
  }

  append(result.images, writeProfiles(sweeps[0], options.outputDir));
  append(result.images, writeSensitivity(sweeps[1], true, options.outputDir));
  append(result.images, writeSensitivity(sweeps[2], false, options.outputDir));
  for (const ComparisonFiles& files :
       {writeTable1(table1, options.outputDir), writeTable2(sweeps[1], sweeps[2], options.outputDir)}) {
    result.tables.push_back(files.markdown);
    result.tables.push_back(files.csv);
  }
  return result;
}

}  // namespace buoysim::study
