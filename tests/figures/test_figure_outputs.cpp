// Figures of short runs: every figure is written and the CSV beside it holds exactly the
// data plotted; `figures --paper` on short runs writes all figures and tables, and its
// Fig. 7 data show the top tension growing about quadratically with the current.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "app/paper_figures.hpp"
#include "app/run_figures.hpp"
#include "app/simulate_command.hpp"
#include "core/statics.hpp"
#include "plot/csv_table.hpp"
#include "plot/units.hpp"
#include "scene/scene_loader.hpp"
#include "sweep_fixture.hpp"

namespace buoysim::app {
namespace {

using test::scratchDir;

std::vector<double> inKilonewtons(const std::vector<double>& values_N) {
  std::vector<double> values_kN;
  for (double value : values_N) values_kN.push_back(kilonewtonsFromNewtons(value));
  return values_kN;
}

TEST(RunFigures, EveryFigureIsWrittenAndItsCsvHoldsThePlottedData) {
  const auto dir = scratchDir("run_figures");
  const SceneDef scene = loadScene("scenes/paper.yaml", {"simulation.duration_s=60", "simulation.analysis_start_s=20",
                                                         "line.elements=12"});
  const Model model(scene.model);
  const StaticsResult statics = solveStatics(model);
  RunAnalysis analysis(analysisWindowFor(scene.simulation, scene.model.waves));
  const std::vector<double> grid_s = outputGrid(scene.simulation);
  const RecordedRun run = simulateAndRecord(scene, "scenes/paper.yaml", model, statics, dir, grid_s,
                                            [&analysis](const Frame& frame) { return analysis(frame); });
  ASSERT_EQ(run.result.status, RunStatus::Completed) << run.result.failure;
  const std::vector<std::filesystem::path> images = writeRunFigures(scene, model, analysis, dir / "figures");
  ASSERT_EQ(images.size(), 8u);  // four figures, PNG and SVG
  for (const auto& image : images) EXPECT_GT(std::filesystem::file_size(image), 5000u) << image;

  const CsvTable profile = CsvTable::read(dir / "figures" / "profile.csv");
  EXPECT_EQ(profile.numericColumn("x_m"), analysis.meanNodeX_m());
  EXPECT_EQ(profile.numericColumn("z_down_m"), analysis.meanNodeZ_m());
  EXPECT_EQ(profile.numericColumn("x_min_m"), analysis.envelope().xMin_m);
  EXPECT_EQ(profile.numericColumn("z_max_down_m"), analysis.envelope().zMax_down_m);
  EXPECT_EQ(profile.numericColumn("clump")[model.clumpNodes().front()], 1.0);

  const CsvTable coloured = CsvTable::read(dir / "figures" / "tension_profile.csv");
  EXPECT_EQ(coloured.numericColumn("tension_kN"), inKilonewtons(analysis.elementMeanTension_N()));

  const CsvTable series = CsvTable::read(dir / "figures" / "tension_timeseries.csv");
  EXPECT_EQ(series.numericColumn("time_s"), analysis.time_s());
  EXPECT_EQ(series.numericColumn("top_tension_kN"), inKilonewtons(analysis.topTension_N()));
  EXPECT_EQ(series.numericColumn("anchor_tension_kN"), inKilonewtons(analysis.anchorTension_N()));

  const CsvTable range = CsvTable::read(dir / "figures" / "tension_range.csv");
  EXPECT_EQ(range.numericColumn("min_tension_kN"), inKilonewtons(analysis.elementMinTension_N()));
  EXPECT_EQ(range.numericColumn("max_tension_kN"), inKilonewtons(analysis.elementMaxTension_N()));
  EXPECT_EQ(range.rowCount(), 12u);
}

// Least-squares slope of log(y) against log(x).
double logLogExponent(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < x.size(); ++i) {
    lx.push_back(std::log(x[i]));
    ly.push_back(std::log(y[i]));
  }
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(lx.begin(), lx.end(), 0.0) / n;
  const double my = std::accumulate(ly.begin(), ly.end(), 0.0) / n;
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < lx.size(); ++i) {
    sxy += (lx[i] - mx) * (ly[i] - my);
    sxx += (lx[i] - mx) * (lx[i] - mx);
  }
  return sxy / sxx;
}

TEST(PaperFigures, ShortRunsWriteEveryFigureAndTableAndFig7IsAboutQuadratic) {
  const auto dir = scratchDir("paper");
  PaperFiguresOptions options;
  options.outputDir = dir;
  options.overrides = {"simulation.duration_s=150", "simulation.analysis_start_s=50", "line.elements=20"};
  const PaperFiguresResult result = writePaperFigures(options);
  EXPECT_EQ(result.runCount, 21u);
  EXPECT_EQ(result.failedRuns, 0u);
  EXPECT_EQ(result.images.size(), 6u);  // Fig. 6, 7, 8 as PNG and SVG
  EXPECT_EQ(result.tables.size(), 4u);  // Tables 1 and 2 as Markdown and CSV
  for (const auto& file : result.images) EXPECT_TRUE(std::filesystem::exists(file)) << file;

  // The figure's CSV holds the sweep's statistics, exactly.
  const CsvTable fig7 = CsvTable::read(dir / "fig7_current.csv");
  const CsvTable sweep = CsvTable::read(dir / "fig7_current" / "sweep.csv");
  EXPECT_EQ(fig7.numericColumn("current_m_s"), sweep.numericColumn("current.speed_m_s"));
  EXPECT_EQ(fig7.numericColumn("mean_N"), sweep.numericColumn("top_tension_mean"));
  EXPECT_EQ(fig7.numericColumn("std_N"), sweep.numericColumn("top_tension_std"));
  const CsvTable reference = CsvTable::read(dir / "fig7_current_reference.csv");
  EXPECT_EQ(reference.rowCount(), 10u);  // Table 2 cases 1-5: minimum and standard deviation

  const std::vector<double> current = fig7.numericColumn("current_m_s");
  const std::vector<double> mean = fig7.numericColumn("mean_N");
  for (std::size_t i = 1; i < mean.size(); ++i) EXPECT_GT(mean[i], mean[i - 1]) << "at U = " << current[i];
  const double exponent = logLogExponent(current, mean);
  EXPECT_GT(exponent, 1.5);
  EXPECT_LT(exponent, 2.5);

  const CsvTable profiles = CsvTable::read(dir / "fig6_profiles.csv");
  EXPECT_EQ(profiles.rowCount(), 6u * 21u);  // six currents, 21 nodes each
}

}  // namespace
}  // namespace buoysim::app
