#include <gtest/gtest.h>

#include "file_checks.hpp"
#include "plot/csv_table.hpp"
#include "plot/profile_figure.hpp"
#include "synthetic_data.hpp"

namespace buoysim {
namespace {

ProfileFamilyFigure paperFamily(bool withEnvelopes) {
  ProfileFamilyFigure figure;
  figure.title = "Mean rope profiles for a range of currents, H = 1 m, T = 10 s, h = 60 m";
  figure.waterDepth_m = test::kDepth_m;
  for (double current : {0.15, 0.3, 0.5, 0.75, 1.0, 1.5}) {
    const test::SyntheticProfile p = test::syntheticProfile(current);
    ProfileSeries s;
    char label[32];
    std::snprintf(label, sizeof label, "U = %.2f m/s", current);
    s.label = label;
    s.x_m = p.x_m;
    s.z_down_m = p.z_down_m;
    s.clumpNodes = {test::kClumpNode};
    if (withEnvelopes) s.envelope = test::syntheticEnvelope(current, 1.0);
    figure.series.push_back(s);
  }
  return figure;
}

TEST(ProfileFamilyFigure, WritesPngSvgAndTheDataItPlots) {
  const ProfileFamilyFigure figure = paperFamily(true);
  const FigureOutput output = test::figureOutput("profile_family", "fig6_profiles");
  const FigureFiles files = writeProfileFamilyFigure(output, figure);

  ASSERT_EQ(files.images.size(), 2u);
  test::expectPng(files.images[0]);
  test::expectSvg(files.images[1]);
  test::expectNoTemporaries(output.directory);

  ASSERT_EQ(files.tables.size(), 1u);
  const CsvTable table = CsvTable::read(files.tables[0]);
  EXPECT_EQ(table.columns()[table.columnIndex("z_down_m")].unit, "m");
  std::size_t row = 0;
  for (const ProfileSeries& s : figure.series) {
    for (std::size_t i = 0; i < s.x_m.size(); ++i, ++row) {
      ASSERT_LT(row, table.rowCount());
      EXPECT_EQ(table.cell(row, table.columnIndex("series")), s.label);
      EXPECT_EQ(table.number(row, table.columnIndex("x_m")), s.x_m[i]);
      EXPECT_EQ(table.number(row, table.columnIndex("z_down_m")), s.z_down_m[i]);
      EXPECT_EQ(table.number(row, table.columnIndex("x_min_m")), s.envelope->xMin_m[i]);
      EXPECT_EQ(table.number(row, table.columnIndex("z_max_down_m")), s.envelope->zMax_down_m[i]);
      EXPECT_EQ(table.cell(row, table.columnIndex("clump")), i == test::kClumpNode ? "1" : "0");
    }
  }
  EXPECT_EQ(row, table.rowCount());
}

TEST(ProfileFamilyFigure, EqualAspectWithoutEnvelopesLeavesEnvelopeCellsEmpty) {
  ProfileFamilyFigure figure = paperFamily(false);
  figure.equalAspect = true;
  const FigureOutput output = test::figureOutput("profile_family_equal", "profiles_equal_aspect",
                                                 {PlotDevice::Png, PlotDevice::Pdf});
  const FigureFiles files = writeProfileFamilyFigure(output, figure);
  test::expectPng(files.images[0]);
  EXPECT_GT(std::filesystem::file_size(files.images[1]), 5000u);
  const CsvTable table = CsvTable::read(files.tables[0]);
  EXPECT_TRUE(std::isnan(table.number(0, table.columnIndex("x_min_m"))));
}

TEST(ProfileFamilyFigure, RejectsMismatchedArrays) {
  ProfileFamilyFigure figure = paperFamily(false);
  figure.series[0].z_down_m.pop_back();
  const FigureOutput output = test::figureOutput("profile_bad", "bad");
  EXPECT_THROW(writeProfileFamilyFigure(output, figure), std::invalid_argument);
}

}  // namespace
}  // namespace buoysim
