// The plan of the mean line: its files and table, and its pixels read back: north is up
// and east right, and the line's colours follow its colour bar (shallow at the top of the
// bar, as on the profiles' depth axis). The profiles' own horizontal axis: X by default,
// the distance along a plane in columns named s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "file_checks.hpp"
#include "plot/csv_table.hpp"
#include "plot/plan_figure.hpp"
#include "plot/profile_figure.hpp"
#include "plot/tension_profile_figure.hpp"
#include "png_checks.hpp"
#include "synthetic_data.hpp"

namespace buoysim {
namespace {

using test::centroidOfDifference;
using test::Image;
using test::maskWhere;
using test::readPng;

// A straight line from the anchor at (0, 0, 60 m) up to the buoy 50 m towards heading_deg,
// with a clump at node 4 and a bow of bow_m to the right of the heading in the middle.
PlanFigure straightLine(double heading_deg, double bow_m = 0.0) {
  PlanFigure figure;
  figure.title = "Mean line seen from above";
  figure.subtitle = "a test";
  const double c = std::cos(heading_deg * std::numbers::pi / 180.0);
  const double s = std::sin(heading_deg * std::numbers::pi / 180.0);
  for (int i = 0; i <= 10; ++i) {  // node 0 = buoy
    const double along = 50.0 - 5.0 * i;
    const double off = bow_m * std::sin(std::numbers::pi * i / 10.0);
    figure.x_m.push_back(along * c - off * s);
    figure.y_m.push_back(along * s + off * c);
    figure.z_down_m.push_back(0.5 + 5.95 * i);
    figure.offPlane_m.push_back(off);
  }
  figure.clumpNodes = {4};
  figure.planeHeading_deg = heading_deg;
  return figure;
}

Image drawn(const std::string& testName, const PlanFigure& figure) {
  return readPng(
      writePlanFigure(test::figureOutput(testName, kPlanFigureName, {PlotDevice::Png}), figure)
          .images.at(0));
}

// viridis' ends: yellow (t = 1) and dark purple (t = 0).
std::vector<bool> yellow(const Image& image) {
  return maskWhere(image, [](int r, int g, int b) { return r > 180 && g > 180 && b < 110; });
}
std::vector<bool> purple(const Image& image) {
  return maskWhere(image,
                   [](int r, int g, int b) { return r < 110 && g < 60 && b > 60 && b - g > 30; });
}

// The frame's right edge: the rightmost column of ink nearly as long as the longest (the
// colour bar's outline beside it is shorter).
int frameRightColumn(const Image& image) {
  const std::vector<bool> ink =
      maskWhere(image, [](int r, int g, int b) { return r + g + b < 200; });
  std::vector<int> count(static_cast<std::size_t>(image.width));
  for (std::size_t p = 0; p < ink.size(); ++p)
    if (ink[p]) ++count[p % static_cast<std::size_t>(image.width)];
  const int longest = *std::max_element(count.begin(), count.end());
  int right = 0;
  for (int x = 0; x < image.width; ++x)
    if (count[static_cast<std::size_t>(x)] > 0.8 * longest) right = x;
  return right;
}

// mask inside (left of) or beside (right of) the frame only.
std::vector<bool> leftOf(const Image& image, std::vector<bool> mask, int column, bool inside) {
  for (std::size_t p = 0; p < mask.size(); ++p)
    if ((static_cast<int>(p % static_cast<std::size_t>(image.width)) < column) != inside)
      mask[p] = false;
  return mask;
}

TEST(PlanFigure, WritesImagesAndTheLinesNodes) {
  const PlanFigure figure = straightLine(35.0, 4.0);
  const FigureOutput output = test::figureOutput("plan_figure", kPlanFigureName);
  const FigureFiles files = writePlanFigure(output, figure);
  ASSERT_EQ(files.images.size(), 2u);
  test::expectPng(files.images[0]);
  test::expectSvg(files.images[1]);
  test::expectNoTemporaries(output.directory);
  const CsvTable table = CsvTable::read(files.tables.at(0));
  EXPECT_EQ(table.numericColumn("x_north_m"), figure.x_m);
  EXPECT_EQ(table.numericColumn("y_east_m"), figure.y_m);
  EXPECT_EQ(table.numericColumn("z_down_m"), figure.z_down_m);
  EXPECT_EQ(table.numericColumn("off_plane_m"), figure.offPlane_m);
  EXPECT_EQ(table.numericColumn("clump")[4], 1.0);
  EXPECT_EQ(table.columns()[table.columnIndex("off_plane_m")].unit, "m");
}

// A line to the north and a line to the east: the shallow, yellow end of the line is the
// buoy's, up or right of the anchor's deep purple end; beside the frame, the colour bar has
// yellow (shallow) at its top and purple (deep) at its foot, as its labels.
TEST(PlanFigure, NorthIsUpEastIsRightAndTheColoursFollowTheBar) {
  struct Ends {
    test::Centroid shallow, deep, barTop, barFoot;
  };
  const auto endsOf = [](const Image& image) {
    const int right = frameRightColumn(image);
    const std::vector<bool> none(yellow(image).size());
    return Ends{centroidOfDifference(image, leftOf(image, yellow(image), right, true), none),
                centroidOfDifference(image, leftOf(image, purple(image), right, true), none),
                centroidOfDifference(image, leftOf(image, yellow(image), right, false), none),
                centroidOfDifference(image, leftOf(image, purple(image), right, false), none)};
  };
  const Ends north = endsOf(drawn("plan_north", straightLine(0.0)));
  const Ends east = endsOf(drawn("plan_east", straightLine(90.0)));
  for (const Ends* ends : {&north, &east}) {
    for (const test::Centroid* c : {&ends->shallow, &ends->deep, &ends->barTop, &ends->barFoot}) {
      ASSERT_GT(c->pixels, 100u);
    }
    EXPECT_LT(ends->barTop.row, ends->barFoot.row - 100.0);
    EXPECT_NEAR(ends->barTop.x, ends->barFoot.x, 5.0);
  }
  EXPECT_LT(north.shallow.row, north.deep.row - 200.0)
      << "the buoy to the north is drawn above the anchor";
  EXPECT_NEAR(north.shallow.x, north.deep.x, 5.0);
  EXPECT_GT(east.shallow.x, east.deep.x + 200.0)
      << "the buoy to the east is drawn right of the anchor";
  EXPECT_NEAR(east.shallow.row, east.deep.row, 5.0);
}

TEST(PlanFigure, RejectsInconsistentInput) {
  const FigureOutput output = test::figureOutput("plan_bad", kPlanFigureName);
  PlanFigure ragged = straightLine(10.0);
  ragged.z_down_m.pop_back();
  EXPECT_THROW(writePlanFigure(output, ragged), std::invalid_argument);
  PlanFigure single = straightLine(10.0);
  single.x_m.resize(1);
  single.y_m.resize(1);
  single.z_down_m.resize(1);
  single.offPlane_m.clear();
  EXPECT_THROW(writePlanFigure(output, single), std::invalid_argument);
  PlanFigure badHeading = straightLine(10.0);
  badHeading.planeHeading_deg = std::nan("");
  EXPECT_THROW(writePlanFigure(output, badHeading), std::invalid_argument);
}

// Profiles in a plane other than X say so: the axis label names the heading and the
// columns are s, not x.
TEST(ProfileHorizontal, XByDefaultAndTheDistanceAlongAPlane) {
  EXPECT_EQ(ProfileHorizontal{}.axisLabel, kProfileXLabel);
  EXPECT_EQ(ProfileHorizontal{}.column("_min_m"), "x_min_m");
  const ProfileHorizontal along = profileHorizontalAlong(47.0);
  EXPECT_EQ(along.axisLabel, "Horizontal distance from anchor along 47° (m)");
  EXPECT_EQ(profileHorizontalAlong(-0.02).axisLabel,
            "Horizontal distance from anchor along 0° (m)");
  ProfilePlane plusX;
  EXPECT_EQ(profileHorizontalOf(plusX).columnPrefix, "x");
  ProfilePlane plane = plusX;
  plane.headingX = std::cos(0.5);
  plane.headingY = std::sin(0.5);
  EXPECT_EQ(profileHorizontalOf(plane).axisLabel,
            profileHorizontalAlong(plane.heading_deg()).axisLabel);
  const ProfilePlane same[] = {plane, plane};
  EXPECT_EQ(profileHorizontalOf(same).columnPrefix, "s");
  const ProfilePlane mixed[] = {plusX, plane};
  EXPECT_EQ(profileHorizontalOf(mixed).axisLabel, profileHorizontalTowardsEachBuoy().axisLabel);

  const test::SyntheticProfile p = test::syntheticProfile(0.5);
  ProfileFamilyFigure family;
  family.horizontal = along;
  family.series.push_back(
      {"Mean profile", p.x_m, p.z_down_m, test::syntheticEnvelope(0.5, 1.0), {}});
  const CsvTable profile = CsvTable::read(
      writeProfileFamilyFigure(test::figureOutput("profile_along", "profile"), family)
          .tables.at(0));
  EXPECT_EQ(profile.numericColumn("s_m"), p.x_m);
  EXPECT_EQ(profile.numericColumn("s_max_m"), family.series[0].envelope->xMax_m);
  EXPECT_THROW(profile.columnIndex("x_m"), std::out_of_range);

  TensionProfileFigure coloured;
  coloured.horizontal = along;
  coloured.x_m = p.x_m;
  coloured.z_down_m = p.z_down_m;
  coloured.elementTension_N.assign(p.x_m.size() - 1, 500.0);
  const CsvTable segments =
      CsvTable::read(writeTensionProfileFigure(
                         test::figureOutput("tension_profile_along", "tension_profile"), coloured)
                         .tables.at(0));
  EXPECT_EQ(segments.number(0, segments.columnIndex("s_start_m")), p.x_m[0]);
  EXPECT_EQ(segments.number(0, segments.columnIndex("s_end_m")), p.x_m[1]);
}

}  // namespace
}  // namespace buoysim
