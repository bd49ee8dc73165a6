// The watch-circle figure: its files and tables, and its pixels read back: the circle is
// round (one metre as long across as up), north is up and east right, the arrows point
// where the water goes, and a sinker's track is a second line in its own colour.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <numbers>
#include <optional>

#include "analysis/watch_circle.hpp"
#include "file_checks.hpp"
#include "plot/csv_table.hpp"
#include "plot/figure_style.hpp"
#include "plot/watch_circle_figure.hpp"
#include "png_checks.hpp"
#include "synthetic_data.hpp"

namespace buoysim {
namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

WatchCircleFigure withCircle(WatchCircleFigure figure) {
  figure.circle =
      computeWatchCircle(figure.time_s, figure.x_m, figure.y_m, figure.anchorX_m, figure.anchorY_m);
  return figure;
}

// A plausible track, not physics: pushed ~45 m downstream by a current towards 60°,
// surging along the waves (towards 0°, period 10 s) and wandering slowly; 10 Hz, 100-600 s.
WatchCircleFigure driftingBuoy() {
  WatchCircleFigure figure;
  figure.sceneName = "paper_3d";
  figure.anchorX_m = 0.0;
  figure.anchorY_m = 0.0;
  for (int k = 0; k <= 5000; ++k) {
    const double t = 100.0 + 0.1 * k;
    const double along = 45.0 + 2.5 * std::sin(0.021 * t) + 0.8 * std::sin(0.13 * t + 1.0);
    const double across = 3.0 * std::sin(0.017 * t + 0.4) + 1.2 * std::cos(0.071 * t);
    const double surge = 1.5 * std::sin(2.0 * std::numbers::pi * t / 10.0);
    figure.time_s.push_back(t);
    figure.x_m.push_back(along * std::cos(radians(60.0)) - across * std::sin(radians(60.0)) +
                         surge);
    figure.y_m.push_back(along * std::sin(radians(60.0)) + across * std::cos(radians(60.0)));
  }
  figure.waveDirection_deg = 0.0;
  figure.currentDirection_deg = 60.0;
  return withCircle(std::move(figure));
}

// A buoy going round a circle of radius_m about a centre offset_m from the anchor.
WatchCircleFigure circlingBuoy(double offset_m, double bearing_deg, double radius_m) {
  WatchCircleFigure figure;
  figure.sceneName = "circle";
  figure.anchorX_m = 10.0;
  figure.anchorY_m = -5.0;
  const double centreX = figure.anchorX_m + offset_m * std::cos(radians(bearing_deg));
  const double centreY = figure.anchorY_m + offset_m * std::sin(radians(bearing_deg));
  for (int k = 0; k < 720; ++k) {
    const double phase = 2.0 * std::numbers::pi * k / 720.0;
    figure.time_s.push_back(0.5 * k);
    figure.x_m.push_back(centreX + radius_m * std::cos(phase));
    figure.y_m.push_back(centreY + radius_m * std::sin(phase));
  }
  return withCircle(std::move(figure));
}

// A buoy surging ±amplitude_m along a line through a centre offset_m from the anchor.
WatchCircleFigure surgingBuoy(double offset_m, double bearing_deg, double amplitude_m) {
  WatchCircleFigure figure;
  figure.sceneName = "surge";
  for (int k = 0; k < 400; ++k) {
    const double along = offset_m + amplitude_m * std::sin(2.0 * std::numbers::pi * k / 100.0);
    figure.time_s.push_back(0.1 * k);
    figure.x_m.push_back(along * std::cos(radians(bearing_deg)));
    figure.y_m.push_back(along * std::sin(radians(bearing_deg)));
  }
  return withCircle(std::move(figure));
}

using test::Box;
using test::Centroid;
using test::centroidOfDifference;
using test::Image;
using test::largestComponent;
using test::maskOf;
using test::maskWhere;
using test::readPng;

// The thin blue track, however faint its anti-aliasing makes it: blue well above red and
// above green (white, greys, ink, purple, orange and green are not).
std::vector<bool> trackMask(const Image& image) {
  return maskWhere(image, [](int r, int g, int b) { return b - r > 40 && b > g + 10; });
}

Image drawnPng(const std::string& testName, const WatchCircleFigure& figure,
               FigureStyle style = {}) {
  FigureOutput output = test::figureOutput(testName, kWatchCircleFigureName, {PlotDevice::Png});
  output.style = style;
  return readPng(writeWatchCircleFigure(output, figure).images.at(0));
}

constexpr Rgb kMeanColour = {204, 121, 167};  // palette::family(3), the circle about the mean

// Also the sample to look at: <tmp>/buoysim_watch_circle/watch_circle.png.
TEST(WatchCircleFigure, WritesImagesTrackAndSummary) {
  const WatchCircleFigure figure = driftingBuoy();
  FigureOutput output;
  output.directory = std::filesystem::temp_directory_path() / "buoysim_watch_circle";
  output.name = kWatchCircleFigureName;
  std::filesystem::remove_all(output.directory);
  const FigureFiles files = writeWatchCircleFigure(output, figure);
  std::cout << "watch circle figure: " << files.images.at(0).string() << "\n";

  ASSERT_EQ(files.images.size(), 2u);
  test::expectPng(files.images[0]);
  test::expectSvg(files.images[1]);
  test::expectNoTemporaries(output.directory);
  const Image png = readPng(files.images[0]);
  EXPECT_EQ(png.width, output.style.width_px);
  EXPECT_EQ(png.height, output.style.height_px);

  ASSERT_EQ(files.tables.size(), 2u);
  const CsvTable track = CsvTable::read(files.tables[0]);
  EXPECT_EQ(files.tables[0].filename(), "watch_circle.csv");
  ASSERT_EQ(track.rowCount(), figure.time_s.size());
  EXPECT_EQ(track.columns()[track.columnIndex("x_north_m")].unit, "m");
  for (std::size_t i = 0; i < track.rowCount(); i += 250) {
    EXPECT_EQ(track.number(i, track.columnIndex("time_s")), figure.time_s[i]);
    EXPECT_EQ(track.number(i, track.columnIndex("x_north_m")), figure.x_m[i]);
    EXPECT_EQ(track.number(i, track.columnIndex("y_east_m")), figure.y_m[i]);
  }

  const CsvTable summary = CsvTable::read(files.tables[1]);
  EXPECT_EQ(files.tables[1].filename(), "watch_circle_summary.csv");
  ASSERT_EQ(summary.rowCount(), 1u);
  const WatchCircle& c = figure.circle;
  EXPECT_EQ(summary.number(0, summary.columnIndex("max_distance_m")), c.maxDistance_m);
  EXPECT_EQ(summary.number(0, summary.columnIndex("max_distance_time_s")), c.maxDistanceTime_s);
  EXPECT_EQ(summary.number(0, summary.columnIndex("mean_x_north_m")), c.meanX_m);
  EXPECT_EQ(summary.number(0, summary.columnIndex("mean_y_east_m")), c.meanY_m);
  EXPECT_EQ(summary.number(0, summary.columnIndex("mean_offset_m")), c.meanOffset_m);
  EXPECT_EQ(summary.number(0, summary.columnIndex("mean_bearing_deg")), c.meanBearing_deg);
  EXPECT_EQ(summary.columns()[summary.columnIndex("mean_bearing_deg")].unit, "deg");
  EXPECT_EQ(summary.number(0, summary.columnIndex("radius95_m")), c.radius95_m);
  EXPECT_EQ(summary.number(0, summary.columnIndex("samples")), c.samples);
  EXPECT_EQ(summary.number(0, summary.columnIndex("wave_towards_deg")), 0.0);
  EXPECT_EQ(summary.number(0, summary.columnIndex("current_towards_deg")), 60.0);
  // The synthetic buoy sits about 45 m towards the current.
  EXPECT_NEAR(c.meanBearing_deg, 60.0, 5.0);
  EXPECT_NEAR(c.meanOffset_m, 45.0, 3.0);
}

TEST(WatchCircleFigure, WithoutWavesOrCurrentTheDirectionCellsAreEmpty) {
  const WatchCircleFigure figure = circlingBuoy(0.0, 0.0, 8.0);  // round the anchor
  const FigureFiles files =
      writeWatchCircleFigure(test::figureOutput("watch_circle_calm", "watch_circle"), figure);
  test::expectPng(files.images.at(0));
  test::expectSvg(files.images.at(1));
  const CsvTable summary = CsvTable::read(files.tables.at(1));
  EXPECT_TRUE(std::isnan(summary.number(0, summary.columnIndex("wave_towards_deg"))));
  EXPECT_TRUE(std::isnan(summary.number(0, summary.columnIndex("current_towards_deg"))));
  EXPECT_EQ(summary.number(0, summary.columnIndex("mean_bearing_deg")), 0.0);
}

// PLplot ends the process on a window of no width: a buoy that never leaves its anchor
// (circles of radius 0) must still give a figure.
TEST(WatchCircleFigure, OneSampleOnTheAnchorStillDraws) {
  WatchCircleFigure figure;
  figure.time_s = {100.0};
  figure.x_m = {3.0};
  figure.y_m = {4.0};
  figure.anchorX_m = 3.0;
  figure.anchorY_m = 4.0;
  figure.currentDirection_deg = 400.0;  // 40°
  figure = withCircle(std::move(figure));
  const FigureFiles files =
      writeWatchCircleFigure(test::figureOutput("watch_circle_still", "watch_circle"), figure);
  test::expectPng(files.images.at(0));
  const CsvTable summary = CsvTable::read(files.tables.at(1));
  EXPECT_EQ(summary.number(0, summary.columnIndex("max_distance_m")), 0.0);
  EXPECT_EQ(summary.number(0, summary.columnIndex("current_towards_deg")), 40.0);
}

// One metre as many pixels across as up: the circle about the mean has a square bounding
// box, on the default page, a squarer one and a wide one.
TEST(WatchCircleFigure, CircleIsRoundOnThePage) {
  const WatchCircleFigure figure = circlingBuoy(25.0, 130.0, 18.0);
  for (const FigureStyle& style :
       {FigureStyle{}, FigureStyle::scaledTo(1200, 1000), FigureStyle::scaledTo(1800, 700)}) {
    const Image png = drawnPng("watch_circle_round_" + std::to_string(style.width_px) + "x" +
                                   std::to_string(style.height_px),
                               figure, style);
    ASSERT_EQ(png.width, style.width_px);
    const Box ring = largestComponent(png, maskOf(png, kMeanColour));
    EXPECT_GT(ring.width(), style.height_px / 8) << style.width_px << "x" << style.height_px;
    EXPECT_LE(std::abs(ring.width() - ring.height()), 3)
        << ring.width() << " x " << ring.height() << " px on a " << style.width_px << "x"
        << style.height_px << " page";
  }
}

// A moored buoy's track is a speck beside its offset (0.5 m against 45 m): an inset shows it
// about the mean, its 95 % circle large and round there, on the side of the anchor away
// from the mean.
TEST(WatchCircleFigure, ASpeckOfATrackGetsAnInsetAboutItsMean) {
  const Image northEast = drawnPng("watch_circle_inset_ne", circlingBuoy(45.0, 60.0, 0.5));
  const Image southWest = drawnPng("watch_circle_inset_sw", circlingBuoy(45.0, 240.0, 0.5));
  const Box a = largestComponent(northEast, maskOf(northEast, kMeanColour));
  const Box b = largestComponent(southWest, maskOf(southWest, kMeanColour));
  for (const Box& ring : {a, b}) {
    EXPECT_GT(ring.width(), 100) << "the circle about the mean is large in the inset";
    EXPECT_LE(std::abs(ring.width() - ring.height()), 3) << ring.width() << " x " << ring.height();
  }
  // The buoy to the north-east: the inset south-west of the anchor, and the reverse.
  EXPECT_LT(a.x0 + 200, b.x0);
  EXPECT_GT(a.y0, b.y0 + 120);
}

// North (+X) up, east (+Y) right: a track north of the anchor is drawn above one east of it.
TEST(WatchCircleFigure, NorthIsUpAndEastIsRight) {
  const Image north = drawnPng("watch_circle_north", surgingBuoy(30.0, 0.0, 6.0));
  const Image east = drawnPng("watch_circle_east", surgingBuoy(30.0, 90.0, 6.0));
  const std::vector<bool> northMask = trackMask(north), eastMask = trackMask(east);
  const Centroid n = centroidOfDifference(north, northMask, eastMask);
  const Centroid e = centroidOfDifference(east, eastMask, northMask);
  ASSERT_GT(n.pixels, 100u);
  ASSERT_GT(e.pixels, 100u);
  // Both tracks reach 36 m from the anchor, which the circle through their far ends centres.
  EXPECT_GT(e.x - n.x, 100.0) << "the east track is to the right";
  EXPECT_GT(e.row - n.row, 100.0) << "the north track is higher";
}

// The arrows say where the water goes to: waves towards 0° point up, towards 90° right;
// a current towards 180° points down, towards 270° left.
TEST(WatchCircleFigure, ArrowsPointWhereTheWaterGoes) {
  WatchCircleFigure first = circlingBuoy(20.0, 45.0, 5.0);
  first.waveDirection_deg = 0.0;
  first.currentDirection_deg = 180.0;
  WatchCircleFigure second = first;
  second.waveDirection_deg = 90.0;
  second.currentDirection_deg = -90.0;  // 270°
  const Image a = drawnPng("watch_circle_arrows_a", first);
  const Image b = drawnPng("watch_circle_arrows_b", second);
  for (const auto& [colour, name, sign] : {std::tuple{palette::family(1), "waves", 1.0},
                                           std::tuple{palette::family(2), "current", -1.0}}) {
    const std::vector<bool> maskA = maskOf(a, colour, 40), maskB = maskOf(b, colour, 40);
    const Centroid onlyA = centroidOfDifference(a, maskA, maskB);
    const Centroid onlyB = centroidOfDifference(b, maskB, maskA);
    ASSERT_GT(onlyA.pixels, 50u) << name;
    ASSERT_GT(onlyB.pixels, 50u) << name;
    // waves: A above the centre, B right of it; current: A below, B left.
    EXPECT_GT(sign * (onlyB.x - onlyA.x), 20.0) << name;
    EXPECT_GT(sign * (onlyB.row - onlyA.row), 20.0) << name;
    EXPECT_NEAR(std::abs(onlyB.x - onlyA.x), std::abs(onlyB.row - onlyA.row), 6.0)
        << name << ": the two arrows are at right angles and of one length";
  }
}

// A sinker dragged 12 m from the anchor towards bearing_deg, over the buoy's times.
WatchCircleFigure withSinkerDragged(WatchCircleFigure figure, double bearing_deg) {
  for (std::size_t k = 0; k < figure.time_s.size(); ++k) {
    const double dragged_m =
        12.0 * static_cast<double>(k) / static_cast<double>(figure.time_s.size() - 1);
    figure.sinkerX_m.push_back(figure.anchorX_m + dragged_m * std::cos(radians(bearing_deg)));
    figure.sinkerY_m.push_back(figure.anchorY_m + dragged_m * std::sin(radians(bearing_deg)));
  }
  return figure;
}

// A sinker's track is drawn in vermillion, which no other line of the figure has, the way it
// went (north-west: up and left), and its CSV columns come with it; without a sinker, neither.
TEST(WatchCircleFigure, ASinkersTrackIsASecondLineInItsOwnColour) {
  const WatchCircleFigure fixed = circlingBuoy(30.0, 45.0, 4.0);
  const WatchCircleFigure northWest = withSinkerDragged(fixed, 315.0);
  const FigureFiles files =
      writeWatchCircleFigure(test::figureOutput("watch_circle_sinker", "watch_circle"), northWest);
  const CsvTable track = CsvTable::read(files.tables.at(0));
  ASSERT_EQ(track.columns().size(), 5u);
  EXPECT_EQ(track.columns()[3].name, "sinker_x_north_m");
  EXPECT_EQ(track.columns()[4].name, "sinker_y_east_m");
  EXPECT_EQ(track.columns()[4].unit, "m");
  EXPECT_EQ(track.numericColumn("sinker_x_north_m"), northWest.sinkerX_m);
  EXPECT_EQ(track.numericColumn("sinker_y_east_m"), northWest.sinkerY_m);
  const FigureFiles fixedFiles =
      writeWatchCircleFigure(test::figureOutput("watch_circle_fixed", "watch_circle"), fixed);
  EXPECT_EQ(CsvTable::read(fixedFiles.tables.at(0)).columns().size(), 3u);

  const Rgb kSinkerColour = palette::family(5);
  const Image without = readPng(fixedFiles.images.at(0));
  const std::vector<bool> none = maskOf(without, kSinkerColour, 40);
  EXPECT_EQ(std::count(none.begin(), none.end(), true), 0);
  const Image a = readPng(files.images.at(0));
  const Image b = drawnPng("watch_circle_sinker_se", withSinkerDragged(fixed, 135.0));
  const Box up = largestComponent(a, maskOf(a, kSinkerColour, 40));
  const Box down = largestComponent(b, maskOf(b, kSinkerColour, 40));
  for (const Box& line : {up, down}) {
    EXPECT_GT(line.width(), 60) << "12 m on a page of ~70 m";
    EXPECT_NEAR(line.width(), line.height(), 6) << "a diagonal";
  }
  EXPECT_LT(up.x1, down.x0 + 10) << "north-west is left of south-east";
  EXPECT_LT(up.y1, down.y0 + 10) << "and above it";
}

TEST(WatchCircleFigure, RejectsInconsistentInput) {
  const FigureOutput output = test::figureOutput("watch_circle_bad", "watch_circle");
  WatchCircleFigure ragged = circlingBuoy(10.0, 0.0, 2.0);
  ragged.y_m.pop_back();
  EXPECT_THROW(writeWatchCircleFigure(output, ragged), std::invalid_argument);
  WatchCircleFigure stale = circlingBuoy(10.0, 0.0, 2.0);
  stale.time_s.pop_back();
  stale.x_m.pop_back();
  stale.y_m.pop_back();
  EXPECT_THROW(writeWatchCircleFigure(output, stale), std::invalid_argument);
  WatchCircleFigure empty;
  EXPECT_THROW(writeWatchCircleFigure(output, empty), std::invalid_argument);
  WatchCircleFigure shortSinker = circlingBuoy(10.0, 0.0, 2.0);
  shortSinker.sinkerX_m.assign(shortSinker.time_s.size() - 1, 0.0);
  shortSinker.sinkerY_m.assign(shortSinker.time_s.size() - 1, 0.0);
  EXPECT_THROW(writeWatchCircleFigure(output, shortSinker), std::invalid_argument);
  WatchCircleFigure raggedSinker = circlingBuoy(10.0, 0.0, 2.0);
  raggedSinker.sinkerX_m.assign(raggedSinker.time_s.size(), 0.0);
  EXPECT_THROW(writeWatchCircleFigure(output, raggedSinker), std::invalid_argument);
  WatchCircleFigure badDirection = circlingBuoy(10.0, 0.0, 2.0);
  badDirection.currentDirection_deg = std::nan("");
  EXPECT_THROW(writeWatchCircleFigure(output, badDirection), std::invalid_argument);
  EXPECT_TRUE(std::filesystem::is_empty(output.directory)) << "nothing written for bad input";
}

}  // namespace
}  // namespace buoysim
