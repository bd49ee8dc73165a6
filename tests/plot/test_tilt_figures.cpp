// The spar's tilt time series: its files hold what was given, its statistics the window's by
// hand, and it refuses what it cannot draw.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>

#include "file_checks.hpp"
#include "plot/csv_table.hpp"
#include "plot/tilt_figures.hpp"
#include "png_checks.hpp"
#include "synthetic_data.hpp"

namespace buoysim {
namespace {

TiltTimeSeriesFigure storm() {
  const test::SyntheticSparRun run = test::syntheticSparStorm();
  TiltTimeSeriesFigure figure;
  figure.sceneName = "spar_storm";
  figure.time_s = run.time_s;
  figure.tilt_deg = run.tilt_deg;
  figure.freeboard_m = run.freeboard_m;
  figure.analysisStart_s = 100.0;
  figure.mostProbableMaximumTilt_deg = 14.2;
  figure.lightDivergence_deg = 10.0;
  return figure;
}

// The row of the stats table with this series and statistic.
std::size_t rowOf(const CsvTable& stats, const std::string& series, const std::string& statistic) {
  for (std::size_t row = 0; row < stats.rowCount(); ++row) {
    if (stats.cell(row, 0) == series && stats.cell(row, 1) == statistic) return row;
  }
  ADD_FAILURE() << "no row " << series << ", " << statistic;
  return 0;
}

bool hasRow(const CsvTable& stats, const std::string& series, const std::string& statistic) {
  for (std::size_t row = 0; row < stats.rowCount(); ++row) {
    if (stats.cell(row, 0) == series && stats.cell(row, 1) == statistic) return true;
  }
  return false;
}

// Also the sample to look at: <tmp>/buoysim_tilt_timeseries/tilt_timeseries.png, in a folder of its own (ctest runs
// the tests in parallel, and one checks its folder for the other's temporaries).
TEST(TiltTimeSeriesFigure, WritesImagesAndTheSeriesItWasGiven) {
  const TiltTimeSeriesFigure figure = storm();
  FigureOutput output;
  output.directory = std::filesystem::temp_directory_path() / "buoysim_tilt_timeseries";
  output.name = kTiltTimeSeriesFigureName;
  std::filesystem::remove(output.directory / "tilt_timeseries.png");
  const FigureFiles files = writeTiltTimeSeriesFigure(output, figure);
  std::cout << "tilt time series figure: " << files.images.at(0).string() << "\n";

  ASSERT_EQ(files.images.size(), 2u);
  test::expectPng(files.images[0]);
  test::expectSvg(files.images[1]);
  test::expectNoTemporaries(output.directory);
  const test::Image png = test::readPng(files.images[0]);
  EXPECT_EQ(png.width, output.style.width_px);
  EXPECT_EQ(png.height, output.style.height_px);

  ASSERT_EQ(files.tables.size(), 2u);
  EXPECT_EQ(files.tables[0].filename(), "tilt_timeseries.csv");
  EXPECT_EQ(files.tables[1].filename(), "tilt_timeseries_stats.csv");
  const CsvTable data = CsvTable::read(files.tables[0]);
  ASSERT_EQ(data.columns().size(), 3u);
  EXPECT_EQ(data.columns()[data.columnIndex("tilt_deg")].unit, "deg");
  EXPECT_EQ(data.columns()[data.columnIndex("freeboard_m")].unit, "m");
  EXPECT_EQ(data.numericColumn("time_s"), figure.time_s);
  EXPECT_EQ(data.numericColumn("tilt_deg"), figure.tilt_deg);
  EXPECT_EQ(data.numericColumn("freeboard_m"), figure.freeboard_m);

  const CsvTable stats = CsvTable::read(files.tables[1]);
  EXPECT_EQ(stats.number(rowOf(stats, "tilt", "mpm"), 2), 14.2);
  EXPECT_EQ(stats.number(rowOf(stats, "tilt", "light_divergence"), 2), 10.0);
  // The synthetic storm's wave groups reach past the divergence, and put the deck awash.
  EXPECT_GT(stats.number(rowOf(stats, "tilt", "max"), 2), 12.0);
  EXPECT_GT(stats.number(rowOf(stats, "tilt", "share_above_divergence"), 2), 0.0);
  EXPECT_LT(stats.number(rowOf(stats, "freeboard", "min"), 2), 0.0);
  EXPECT_EQ(stats.cell(rowOf(stats, "window", "analysis_window_s"), 4), "100-600");
}

// Ten samples at 1 s; the window 2-7 s holds six of them. Outside it the largest tilt (20° at
// 8 s) and the lowest freeboard (-3 m at 0 s), which its statistics must not see.
TiltTimeSeriesFigure handSeries() {
  TiltTimeSeriesFigure figure;
  figure.time_s = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  figure.tilt_deg = {0, 1, 2, 9, 4, 12, 3, 5, 20, 1};
  figure.freeboard_m = {-3, 0.4, 1.0, 0.5, -0.2, 0.3, -0.1, 0.8, 0.6, 0.7};
  figure.analysisStart_s = 2.0;
  figure.analysisEnd_s = 7.0;
  figure.lightDivergence_deg = 4.5;
  figure.mostProbableMaximumTilt_deg = 13.0;
  return figure;
}

// The stats table of the figure, written (as SVG alone) into output/plot_tests/<testName>/.
CsvTable statsOf(const std::string& testName, const TiltTimeSeriesFigure& figure) {
  const FigureOutput output = test::figureOutput(testName, kTiltTimeSeriesFigureName, {PlotDevice::Svg});
  return CsvTable::read(writeTiltTimeSeriesFigure(output, figure).tables.at(1));
}

TEST(TiltTimeSeriesFigure, StatisticsAreTheWindowsByHand) {
  const TiltTimeSeriesFigure figure = handSeries();
  const CsvTable stats = statsOf("tilt_hand", figure);
  EXPECT_EQ(stats.columns()[3].name, "unit");
  // Window tilts 2, 9, 4, 12, 3, 5: mean 35/6, max 12 at 5 s, std sqrt(mean of squared deviations).
  const double mean = 35.0 / 6.0;
  double squares = 0.0;
  for (double tilt : {2.0, 9.0, 4.0, 12.0, 3.0, 5.0}) squares += (tilt - mean) * (tilt - mean);
  EXPECT_DOUBLE_EQ(stats.number(rowOf(stats, "tilt", "mean"), 2), mean);
  EXPECT_EQ(stats.number(rowOf(stats, "tilt", "max"), 2), 12.0);
  EXPECT_EQ(stats.number(rowOf(stats, "tilt", "max"), 4), 5.0);
  EXPECT_EQ(stats.cell(rowOf(stats, "tilt", "max"), 3), "deg");
  EXPECT_DOUBLE_EQ(stats.number(rowOf(stats, "tilt", "std"), 2), std::sqrt(squares / 6.0));
  EXPECT_EQ(stats.number(rowOf(stats, "tilt", "mpm"), 2), 13.0);
  // Above 4.5°: 9, 12 and 5, three of six (the 20° at 8 s is outside the window).
  EXPECT_EQ(stats.number(rowOf(stats, "tilt", "share_above_divergence"), 2), 0.5);
  // Window freeboards 1.0, 0.5, -0.2, 0.3, -0.1, 0.8: the lowest -0.2 m at 4 s, two of six awash.
  EXPECT_DOUBLE_EQ(stats.number(rowOf(stats, "freeboard", "mean"), 2), (1.0 + 0.5 - 0.2 + 0.3 - 0.1 + 0.8) / 6.0);
  EXPECT_EQ(stats.number(rowOf(stats, "freeboard", "min"), 2), -0.2);
  EXPECT_EQ(stats.number(rowOf(stats, "freeboard", "min"), 4), 4.0);
  EXPECT_EQ(stats.cell(rowOf(stats, "freeboard", "min"), 3), "m");
  EXPECT_DOUBLE_EQ(stats.number(rowOf(stats, "freeboard", "awash_share"), 2), 2.0 / 6.0);
  EXPECT_EQ(stats.cell(rowOf(stats, "window", "analysis_window_s"), 4), "2-7");

  // A tilt equal to the divergence still shows the light: it is not above it.
  TiltTimeSeriesFigure atTheEdge = figure;
  atTheEdge.lightDivergence_deg = 5.0;  // 9 and 12 above; 5 at it
  const CsvTable edge = statsOf("tilt_edge", atTheEdge);
  EXPECT_DOUBLE_EQ(edge.number(rowOf(edge, "tilt", "share_above_divergence"), 2), 2.0 / 6.0);

  // Without an MPM and a light, their rows are not there; the window runs to the end.
  TiltTimeSeriesFigure plain = figure;
  plain.mostProbableMaximumTilt_deg.reset();
  plain.lightDivergence_deg.reset();
  plain.analysisEnd_s = std::numeric_limits<double>::infinity();
  const CsvTable bare = statsOf("tilt_plain", plain);
  EXPECT_FALSE(hasRow(bare, "tilt", "mpm"));
  EXPECT_FALSE(hasRow(bare, "tilt", "light_divergence"));
  EXPECT_FALSE(hasRow(bare, "tilt", "share_above_divergence"));
  EXPECT_EQ(bare.number(rowOf(bare, "tilt", "max"), 2), 20.0);
  EXPECT_EQ(bare.number(rowOf(bare, "tilt", "max"), 4), 8.0);
  EXPECT_EQ(bare.cell(rowOf(bare, "window", "analysis_window_s"), 4), "2-9");
}

TEST(TiltTimeSeriesFigure, RefusesEmptyRaggedAndNonFiniteInput) {
  const FigureOutput output = test::figureOutput("tilt_bad", kTiltTimeSeriesFigureName);
  const auto refused = [&output](const TiltTimeSeriesFigure& figure) {
    EXPECT_THROW(writeTiltTimeSeriesFigure(output, figure), std::invalid_argument);
  };
  refused(TiltTimeSeriesFigure{});
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  TiltTimeSeriesFigure figure = handSeries();
  figure.tilt_deg.pop_back();
  refused(figure);
  figure = handSeries();
  figure.freeboard_m.push_back(0.0);
  refused(figure);
  for (std::vector<double> TiltTimeSeriesFigure::*series :
       {&TiltTimeSeriesFigure::time_s, &TiltTimeSeriesFigure::tilt_deg, &TiltTimeSeriesFigure::freeboard_m}) {
    for (double bad : {nan, inf}) {
      figure = handSeries();
      (figure.*series)[3] = bad;
      refused(figure);
    }
  }
  figure = handSeries();
  figure.tilt_deg[3] = -0.5;
  refused(figure);
  figure = handSeries();
  figure.time_s[4] = figure.time_s[3];  // times that do not increase
  refused(figure);
  figure = handSeries();
  figure.analysisStart_s = 9.5;  // after the last sample
  refused(figure);
  figure = handSeries();
  figure.analysisStart_s = 3.2;
  figure.analysisEnd_s = 3.8;  // between two samples
  refused(figure);
  figure = handSeries();
  figure.mostProbableMaximumTilt_deg = nan;
  refused(figure);
  figure = handSeries();
  figure.lightDivergence_deg = 95.0;
  refused(figure);
  EXPECT_TRUE(std::filesystem::is_empty(output.directory)) << "nothing written for bad input";
}

}  // namespace
}  // namespace buoysim
