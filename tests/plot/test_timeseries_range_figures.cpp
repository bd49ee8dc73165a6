#include <gtest/gtest.h>

#include "file_checks.hpp"
#include "plot/csv_table.hpp"
#include "plot/range_figure.hpp"
#include "plot/timeseries_figure.hpp"
#include "synthetic_data.hpp"

namespace buoysim {
namespace {

TensionTimeSeriesFigure oneRun() {
  const test::SyntheticTrace trace = test::syntheticTrace(600.0, 2700.0, 160.0);
  TensionTimeSeriesFigure figure;
  figure.title = "Tension at the buoy and the anchor, H = 2 m, T = 10 s, U = 0.30 m/s";
  figure.time_s = trace.time_s;
  figure.topTension_N = trace.topTension_N;
  figure.anchorTension_N = trace.anchorTension_N;
  figure.analysisStart_s = 100.0;
  return figure;
}

TEST(TensionTimeSeriesFigure, WritesFilesWithThePlottedSeriesAndStatistics) {
  const TensionTimeSeriesFigure figure = oneRun();
  const FigureFiles files =
      writeTensionTimeSeriesFigure(test::figureOutput("timeseries", "tension_time"), figure);
  test::expectPng(files.images.at(0));
  test::expectSvg(files.images.at(1));

  const CsvTable data = CsvTable::read(files.tables.at(0));
  ASSERT_EQ(data.rowCount(), figure.time_s.size());
  for (std::size_t i = 0; i < data.rowCount(); i += 97) {
    EXPECT_EQ(data.number(i, 0), figure.time_s[i]);
    EXPECT_EQ(data.number(i, data.columnIndex("top_tension_kN")), figure.topTension_N[i] / 1000.0);
    EXPECT_EQ(data.number(i, data.columnIndex("anchor_tension_kN")),
              figure.anchorTension_N[i] / 1000.0);
  }

  const WindowStatistics top = windowStatistics(figure.time_s, figure.topTension_N, {100.0, 600.0});
  const CsvTable stats = CsvTable::read(files.tables.at(1));
  ASSERT_GE(stats.rowCount(), 4u);
  EXPECT_EQ(stats.cell(0, 0), "buoy");
  EXPECT_EQ(stats.cell(0, 1), "mean");
  EXPECT_EQ(stats.number(0, 2), top.mean_N / 1000.0);
  EXPECT_EQ(stats.number(1, 2), top.max_N / 1000.0);
  EXPECT_EQ(stats.number(1, 3), top.timeOfMax_s);
  EXPECT_GE(top.timeOfMin_s, 100.0);  // the start-up transient is outside the window
}

TEST(WindowStatistics, MatchesHandComputedValues) {
  const std::vector<double> t = {0, 1, 2, 3, 4};
  const std::vector<double> v = {100, 1, 2, 3, 6};
  const WindowStatistics st = windowStatistics(t, v, {1.0, 4.0});
  EXPECT_EQ(st.sampleCount, 4u);
  EXPECT_DOUBLE_EQ(st.mean_N, 3.0);
  EXPECT_DOUBLE_EQ(st.std_N, std::sqrt(3.5));
  EXPECT_EQ(st.max_N, 6.0);
  EXPECT_EQ(st.timeOfMin_s, 1.0);
  EXPECT_THROW(windowStatistics(t, v, {10.0, 20.0}), std::invalid_argument);
}

TEST(TensionRangeFigure, WritesFilesWithThePlottedRange) {
  TensionRangeFigure figure;
  figure.title = "Tension range along the rope, t = 100-600 s, H = 2 m, U = 0.30 m/s";
  for (std::size_t e = 0; e < test::kElements; ++e) {
    const double s = 1.0 + 2.0 * static_cast<double>(e);
    const double mean = 2700.0 - 6.0 * s + (s < 22.0 ? 500.0 : 0.0);
    figure.arcLength_m.push_back(s);
    figure.meanTension_N.push_back(mean);
    figure.minTension_N.push_back(mean - 150.0 + 1.2 * s);
    figure.maxTension_N.push_back(mean + 220.0 - 1.5 * s);
  }
  figure.clumpArcLength_m = {22.0};
  const FigureFiles files = writeTensionRangeFigure(test::figureOutput("range", "tension_range"), figure);
  test::expectPng(files.images.at(0));
  test::expectSvg(files.images.at(1));
  const CsvTable table = CsvTable::read(files.tables.at(0));
  ASSERT_EQ(table.rowCount(), figure.arcLength_m.size());
  for (std::size_t i = 0; i < table.rowCount(); ++i) {
    EXPECT_EQ(table.number(i, 0), figure.arcLength_m[i]);
    EXPECT_EQ(table.number(i, 1), figure.minTension_N[i] / 1000.0);
    EXPECT_EQ(table.number(i, 2), figure.meanTension_N[i] / 1000.0);
    EXPECT_EQ(table.number(i, 3), figure.maxTension_N[i] / 1000.0);
  }
}

}  // namespace
}  // namespace buoysim
