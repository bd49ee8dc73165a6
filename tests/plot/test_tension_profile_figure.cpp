#include <gtest/gtest.h>

#include "file_checks.hpp"
#include "plot/csv_table.hpp"
#include "plot/tension_profile_figure.hpp"
#include "synthetic_data.hpp"

namespace buoysim {
namespace {

TensionProfileFigure oneRun() {
  const test::SyntheticProfile p = test::syntheticProfile(1.0);
  TensionProfileFigure figure;
  figure.title = "Mean profile coloured by tension, U = 1.0 m/s, H = 1 m, T = 10 s";
  figure.waterDepth_m = test::kDepth_m;
  figure.x_m = p.x_m;
  figure.z_down_m = p.z_down_m;
  figure.clumpNodes = {test::kClumpNode};
  // Buoyant rope: tension falls from the buoy towards the anchor; the clump takes a step.
  for (std::size_t e = 0; e < test::kElements; ++e) {
    const double step = e < test::kClumpNode ? 250.0 : 0.0;
    figure.elementTension_N.push_back(1900.0 + step - 6.0 * static_cast<double>(e));
  }
  return figure;
}

TEST(TensionProfileFigure, WritesFilesAndOneRowPerColouredElement) {
  const TensionProfileFigure figure = oneRun();
  const FigureFiles files =
      writeTensionProfileFigure(test::figureOutput("tension_profile", "profile_tension"), figure);
  test::expectPng(files.images.at(0));
  test::expectSvg(files.images.at(1));
  const CsvTable table = CsvTable::read(files.tables.at(0));
  ASSERT_EQ(table.rowCount(), figure.elementTension_N.size());
  EXPECT_EQ(table.columns()[table.columnIndex("tension_kN")].unit, "kN");
  for (std::size_t e = 0; e < table.rowCount(); ++e) {
    EXPECT_EQ(table.number(e, table.columnIndex("tension_kN")), figure.elementTension_N[e] / 1000.0);
    EXPECT_EQ(table.number(e, table.columnIndex("x_start_m")), figure.x_m[e]);
    EXPECT_EQ(table.number(e, table.columnIndex("z_end_down_m")), figure.z_down_m[e + 1]);
  }
}

TEST(TensionProfileFigure, RejectsATensionPerNode) {
  TensionProfileFigure figure = oneRun();
  figure.elementTension_N.push_back(1.0);
  EXPECT_THROW(writeTensionProfileFigure(test::figureOutput("tension_bad", "bad"), figure),
               std::invalid_argument);
}

}  // namespace
}  // namespace buoysim
