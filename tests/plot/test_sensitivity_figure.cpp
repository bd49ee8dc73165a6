#include <gtest/gtest.h>

#include <cmath>

#include "file_checks.hpp"
#include "plot/csv_table.hpp"
#include "plot/sensitivity_figure.hpp"
#include "plot/units.hpp"
#include "synthetic_data.hpp"

namespace buoysim {
namespace {

// Shaped like the paper's Fig. 7: tension growing about quadratically with current.
SensitivityFigure currentSweep() {
  SensitivityFigure figure;
  figure.title = "Variation of top tension with current, H = 1 m, T = 10 s, h = 60 m";
  figure.parameterLabel = "Current speed U (m/s)";
  figure.parameterColumn = "current_m_s";
  figure.parameterUnit = "m/s";
  for (double u : {0.5, 1.0, 1.5, 2.0, 2.5, 3.0}) {
    const double mean_lbf = 90.0 + 650.0 * u * u;
    figure.parameter.push_back(u);
    figure.mean_N.push_back(newtonsFromLbf(mean_lbf));
    figure.max_N.push_back(newtonsFromLbf(1.12 * mean_lbf));
    figure.min_N.push_back(newtonsFromLbf(0.9 * mean_lbf));
    figure.std_N.push_back(newtonsFromLbf(20.0 + 90.0 * u));
  }
  const double currents[] = {0.5, 1.0, 1.5, 2.0, 3.0};
  const double min_lbf[] = {191, 466, 1178, 2372, 6513};
  const double std_lbf[] = {27, 113, 235, 257, 263};
  for (int i = 0; i < 5; ++i) {
    figure.reference.push_back({currents[i], TensionStatistic::Min, min_lbf[i]});
    figure.reference.push_back({currents[i], TensionStatistic::Std, std_lbf[i]});
  }
  return figure;
}

TEST(SensitivityFigure, WritesFilesWithOursInLbfAndNAndThePapersValues) {
  const SensitivityFigure figure = currentSweep();
  const FigureFiles files =
      writeSensitivityFigure(test::figureOutput("sensitivity", "fig7_tension_vs_current"), figure);
  test::expectPng(files.images.at(0));
  test::expectSvg(files.images.at(1));

  const CsvTable ours = CsvTable::read(files.tables.at(0));
  ASSERT_EQ(ours.rowCount(), figure.parameter.size());
  EXPECT_EQ(ours.columns()[ours.columnIndex("mean_lbf")].unit, "lbf");
  for (std::size_t i = 0; i < ours.rowCount(); ++i) {
    EXPECT_EQ(ours.number(i, ours.columnIndex("current_m_s")), figure.parameter[i]);
    EXPECT_EQ(ours.number(i, ours.columnIndex("mean_lbf")), figure.mean_N[i] / kNewtonsPerLbf);
    EXPECT_EQ(ours.number(i, ours.columnIndex("std_N")), figure.std_N[i]);
    EXPECT_EQ(ours.number(i, ours.columnIndex("min_N")), figure.min_N[i]);
  }
  const CsvTable reference = CsvTable::read(files.tables.at(1));
  ASSERT_EQ(reference.rowCount(), figure.reference.size());
  EXPECT_EQ(reference.cell(0, 1), "min");
  EXPECT_EQ(reference.number(0, 2), 191.0);
  EXPECT_NEAR(reference.number(0, 3), 191.0 * 4.44822, 1e-9);
}

TEST(SensitivityFigure, RejectsMissingStatistics) {
  SensitivityFigure figure = currentSweep();
  figure.std_N.pop_back();
  EXPECT_THROW(writeSensitivityFigure(test::figureOutput("sensitivity_bad", "bad"), figure),
               std::invalid_argument);
}

}  // namespace
}  // namespace buoysim
