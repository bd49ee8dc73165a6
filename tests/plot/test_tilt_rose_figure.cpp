// The spar's tilt rose: its sector counts hold every sample once, in the sector of its heel
// direction (north = +X, bearings towards +Y), drawn where a chart puts that bearing; and it
// refuses what it cannot draw.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <numeric>
#include <utility>

#include "colour/viridis.hpp"
#include "file_checks.hpp"
#include "plot/csv_table.hpp"
#include "plot/direction_compass.hpp"
#include "plot/figure_style.hpp"
#include "plot/tilt_rose_figure.hpp"
#include "png_checks.hpp"
#include "synthetic_data.hpp"

namespace buoysim {
namespace {

// The synthetic storm's analysis window, 100-600 s, with waves towards 30°, the current
// towards 75° and the wind towards 45°.
TiltRoseFigure stormWindow() {
  const test::SyntheticSparRun run = test::syntheticSparStorm();
  TiltRoseFigure figure;
  figure.sceneName = "spar_storm";
  for (std::size_t i = 0; i < run.time_s.size(); ++i) {
    if (run.time_s[i] < 100.0) continue;
    figure.time_s.push_back(run.time_s[i]);
    figure.heelDirection_deg.push_back(run.heelDirection_deg[i]);
    figure.tilt_deg.push_back(run.tilt_deg[i]);
  }
  figure.waveDirection_deg = 30.0;
  figure.currentDirection_deg = 75.0;
  figure.windDirection_deg = 45.0;
  figure.lightDivergence_deg = 10.0;
  return figure;
}

// n samples leaning tilt_deg towards bearing_deg.
TiltRoseFigure leaning(double bearing_deg, double tilt_deg, std::size_t n = 50) {
  TiltRoseFigure figure;
  for (std::size_t i = 0; i < n; ++i) {
    figure.time_s.push_back(0.1 * static_cast<double>(i));
    figure.heelDirection_deg.push_back(bearing_deg);
    figure.tilt_deg.push_back(tilt_deg);
  }
  return figure;
}

long long totalSamples(const CsvTable& cells) {
  const std::vector<double> samples = cells.numericColumn("samples");
  return static_cast<long long>(std::accumulate(samples.begin(), samples.end(), 0.0));
}

// Also the sample to look at: <tmp>/buoysim_tilt_rose/tilt_rose.png, in a folder of its own (ctest runs
// the tests in parallel, and one checks its folder for the other's temporaries).
TEST(TiltRoseFigure, WritesImagesSectorCountsAndSummary) {
  const TiltRoseFigure figure = stormWindow();
  FigureOutput output;
  output.directory = std::filesystem::temp_directory_path() / "buoysim_tilt_rose";
  output.name = kTiltRoseFigureName;
  std::filesystem::remove(output.directory / "tilt_rose.png");
  const FigureFiles files = writeTiltRoseFigure(output, figure);
  std::cout << "tilt rose figure: " << files.images.at(0).string() << "\n";

  ASSERT_EQ(files.images.size(), 2u);
  test::expectPng(files.images[0]);
  test::expectSvg(files.images[1]);
  test::expectNoTemporaries(output.directory);

  ASSERT_EQ(files.tables.size(), 2u);
  EXPECT_EQ(files.tables[0].filename(), "tilt_rose.csv");
  const CsvTable cells = CsvTable::read(files.tables[0]);
  const CsvTable summary = CsvTable::read(files.tables[1]);
  const std::size_t n = figure.time_s.size();
  EXPECT_EQ(totalSamples(cells), static_cast<long long>(n)) << "every sample in one cell";
  const std::vector<double> share = cells.numericColumn("share_pct");
  EXPECT_NEAR(std::accumulate(share.begin(), share.end(), 0.0), 100.0, 1e-9);
  const double ringStep = summary.number(0, summary.columnIndex("ring_step_deg"));
  ASSERT_EQ(cells.rowCount() % 36, 0u);
  const std::size_t rings = cells.rowCount() / 36;
  // The rings reach the largest tilt (over 12°) in steps of 2°.
  EXPECT_EQ(ringStep, 2.0);
  EXPECT_GE(static_cast<double>(rings) * ringStep, summary.number(0, summary.columnIndex("max_tilt_deg")));
  EXPECT_EQ(cells.number(0, cells.columnIndex("direction_from_deg")), 355.0);
  EXPECT_EQ(cells.number(0, cells.columnIndex("direction_to_deg")), 5.0);

  EXPECT_EQ(summary.number(0, summary.columnIndex("samples")), static_cast<double>(n));
  EXPECT_EQ(summary.number(0, summary.columnIndex("time_from_s")), 100.0);
  EXPECT_EQ(summary.number(0, summary.columnIndex("time_to_s")), 600.0);
  // The waves rock it as far either way: the centroid is the mean lean, 3° towards 60°.
  EXPECT_NEAR(summary.number(0, summary.columnIndex("mean_heel_direction_deg")), 60.0, 2.0);
  EXPECT_NEAR(summary.number(0, summary.columnIndex("mean_lean_deg")), 3.0, 0.15);
  EXPECT_EQ(summary.number(0, summary.columnIndex("wave_towards_deg")), 30.0);
  EXPECT_EQ(summary.number(0, summary.columnIndex("current_towards_deg")), 75.0);
  EXPECT_EQ(summary.number(0, summary.columnIndex("wind_towards_deg")), 45.0);
  EXPECT_EQ(summary.number(0, summary.columnIndex("light_divergence_deg")), 10.0);
}

// All samples leaning one way land in that bearing's sector (north = +X at 0°, east = +Y at
// 90°; sectors centred on multiples of 10°), in the outer ring, and nowhere else.
TEST(TiltRoseFigure, ASeriesLeaningOneWayLandsInItsSector) {
  struct Case {
    double bearing_deg;
    double sectorCentre_deg;
  };
  for (const Case& c : {Case{0.0, 0.0}, Case{90.0, 90.0}, Case{4.9, 0.0}, Case{355.0, 0.0}, Case{-90.0, 270.0},
                        Case{725.0, 10.0}, Case{134.99, 130.0}, Case{135.0, 140.0}}) {
    const TiltRoseFigure figure = leaning(c.bearing_deg, 5.0);
    const FigureFiles files =
        writeTiltRoseFigure(test::figureOutput("tilt_rose_one_way", kTiltRoseFigureName, {PlotDevice::Svg}), figure);
    const CsvTable cells = CsvTable::read(files.tables.at(0));
    const CsvTable summary = CsvTable::read(files.tables.at(1));
    std::size_t filled = 0;
    for (std::size_t row = 0; row < cells.rowCount(); ++row) {
      const double samples = cells.number(row, cells.columnIndex("samples"));
      if (samples == 0.0) continue;
      ++filled;
      EXPECT_EQ(samples, 50.0) << c.bearing_deg;
      EXPECT_EQ(cells.number(row, cells.columnIndex("direction_centre_deg")), c.sectorCentre_deg) << c.bearing_deg;
      EXPECT_EQ(cells.number(row, cells.columnIndex("tilt_to_deg")), 5.0) << "the outer ring holds its edge";
    }
    EXPECT_EQ(filled, 1u) << c.bearing_deg;
    EXPECT_NEAR(summary.number(0, summary.columnIndex("mean_heel_direction_deg")),
                std::fmod(std::fmod(c.bearing_deg, 360.0) + 360.0, 360.0), 1e-9);
    EXPECT_NEAR(summary.number(0, summary.columnIndex("mean_lean_deg")), 5.0, 1e-12);
  }
}

test::Image drawnPng(const std::string& testName, const TiltRoseFigure& figure) {
  return test::readPng(
      writeTiltRoseFigure(test::figureOutput(testName, kTiltRoseFigureName, {PlotDevice::Png}), figure).images.at(0));
}

// The centroids of the pixels near colour in a and not in b, and in b and not in a.
std::pair<test::Centroid, test::Centroid> onlyInEach(const test::Image& a, const test::Image& b, const Rgb& colour) {
  const std::vector<bool> maskA = test::maskOf(a, colour, 40), maskB = test::maskOf(b, colour, 40);
  return {test::centroidOfDifference(a, maskA, maskB), test::centroidOfDifference(b, maskB, maskA)};
}

// The fullest cell is viridis' yellow end; a spar leaning north has it above the rose's centre,
// one leaning east right of it, as on a chart.
TEST(TiltRoseFigure, NorthIsUpAndEastIsRight) {
  const Rgb255 top = viridisRgb255(1.0);
  const Rgb yellow{top[0], top[1], top[2]};
  // What one has of yellow and the other not: its cell (the colour bars' ends cancel).
  const auto [n, e] = onlyInEach(drawnPng("tilt_rose_north", leaning(0.0, 5.0)),
                                 drawnPng("tilt_rose_east", leaning(90.0, 5.0)), yellow);
  ASSERT_GT(n.pixels, 200u);
  ASSERT_GT(e.pixels, 200u);
  EXPECT_GT(e.x - n.x, 100.0) << "the east cell is to the right";
  EXPECT_GT(e.row - n.row, 100.0) << "the north cell is higher";
}

// The wind's arrow, on the compass beside the rose, in sky blue: towards 0° it points up from the
// compass' centre, towards 90° right of it.
TEST(TiltRoseFigure, TheWindsArrowPointsWhereTheWindGoes) {
  TiltRoseFigure north = leaning(200.0, 3.0);
  north.windDirection_deg = 0.0;
  TiltRoseFigure east = north;
  east.windDirection_deg = 90.0;
  const auto [onlyA, onlyB] = onlyInEach(drawnPng("tilt_rose_wind_north", north),
                                         drawnPng("tilt_rose_wind_east", east), palette::family(kCompassWindColour));
  ASSERT_GT(onlyA.pixels, 50u);
  ASSERT_GT(onlyB.pixels, 50u);
  EXPECT_GT(onlyB.x - onlyA.x, 20.0) << "the east arrow is right of the north one";
  EXPECT_GT(onlyB.row - onlyA.row, 20.0) << "and the north one above it";
  EXPECT_NEAR(onlyB.x - onlyA.x, onlyB.row - onlyA.row, 6.0) << "two arrows of one length at right angles";
}

TEST(TiltRoseFigure, AnUprightSparHasNoMeanDirection) {
  const FigureFiles files =
      writeTiltRoseFigure(test::figureOutput("tilt_rose_upright_csv", kTiltRoseFigureName), leaning(0.0, 0.0, 3));
  test::expectPng(files.images.at(0));
  const CsvTable summary = CsvTable::read(files.tables.at(1));
  EXPECT_TRUE(std::isnan(summary.number(0, summary.columnIndex("mean_heel_direction_deg"))));
  EXPECT_EQ(summary.number(0, summary.columnIndex("mean_lean_deg")), 0.0);
  EXPECT_TRUE(std::isnan(summary.number(0, summary.columnIndex("wave_towards_deg"))));
  EXPECT_EQ(totalSamples(CsvTable::read(files.tables.at(0))), 3);
}

TEST(TiltRoseFigure, RefusesEmptyRaggedAndNonFiniteInput) {
  const FigureOutput output = test::figureOutput("tilt_rose_bad", kTiltRoseFigureName);
  const auto refused = [&output](const TiltRoseFigure& figure) {
    EXPECT_THROW(writeTiltRoseFigure(output, figure), std::invalid_argument);
  };
  refused(TiltRoseFigure{});
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  TiltRoseFigure figure = leaning(30.0, 2.0, 5);
  figure.heelDirection_deg.pop_back();
  refused(figure);
  figure = leaning(30.0, 2.0, 5);
  figure.tilt_deg.push_back(1.0);
  refused(figure);
  for (std::vector<double> TiltRoseFigure::*series :
       {&TiltRoseFigure::time_s, &TiltRoseFigure::heelDirection_deg, &TiltRoseFigure::tilt_deg}) {
    for (double bad : {nan, inf}) {
      figure = leaning(30.0, 2.0, 5);
      (figure.*series)[2] = bad;
      refused(figure);
    }
  }
  figure = leaning(30.0, 2.0, 5);
  figure.tilt_deg[1] = -1.0;
  refused(figure);
  using Direction = std::optional<double> TiltRoseFigure::*;
  for (Direction direction : {&TiltRoseFigure::waveDirection_deg, &TiltRoseFigure::currentDirection_deg,
                              &TiltRoseFigure::windDirection_deg}) {
    figure = leaning(30.0, 2.0, 5);
    figure.*direction = nan;
    refused(figure);
  }
  figure = leaning(30.0, 2.0, 5);
  figure.lightDivergence_deg = -1.0;
  refused(figure);
  EXPECT_TRUE(std::filesystem::is_empty(output.directory)) << "nothing written for bad input";
}

}  // namespace
}  // namespace buoysim
