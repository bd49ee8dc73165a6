// Figures of short runs: every figure is written and the CSV beside it holds exactly the
// data plotted; `figures --paper` on short runs writes all figures and tables, and its
// Fig. 7 data show the top tension growing about quadratically with the current.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <numeric>
#include <string_view>

#include <nlohmann/json.hpp>

#include "study/paper/paper_figures.hpp"
#include "study/run_figures.hpp"
#include "app/simulate_command.hpp"
#include "study/recorded_run.hpp"
#include "study/run_start.hpp"
#include "core/statics/statics.hpp"
#include "plot/csv_table.hpp"
#include "plot/units.hpp"
#include "scene/scene_loader.hpp"
#include "sweep_fixture.hpp"

namespace buoysim::app {

using study::RecordedRun;
using study::runConditions;
using study::writeRunFigures;
using study::PaperFiguresOptions;
using study::PaperFiguresResult;
using study::writePaperFigures;
namespace {

using test::scratchDir;

std::vector<double> inKilonewtons(const std::vector<double>& values_N) {
  std::vector<double> values_kN;
  for (double value : values_N) values_kN.push_back(kilonewtonsFromNewtons(value));
  return values_kN;
}

// A short run of a scene through the recorder and the analysis, then its figures.
struct ShortRun {
  SceneDef scene;
  RunAnalysis analysis;
  ProfileEnvelope envelopeOfX;  // of the frames' X, gathered beside the analysis
  std::vector<std::filesystem::path> images;
};

ShortRun runFigures(const std::string& scenePath, const std::vector<std::string>& overrides,
                    const std::filesystem::path& dir) {
  const SceneDef scene = loadScene(scenePath, overrides);
  const study::RunStart start(scene);
  const AnalysisWindow window = analysisWindowFor(scene.simulation, scene.model.waves);
  ShortRun run{scene, RunAnalysis(window, mooringSiteOf(start.model)), {}, {}};
  const std::vector<study::FrameConsumer> consumers{study::onOutputGrid(scene, [&run, &window](const Frame& frame) {
    if (frame.time_s >= window.envelopeStart_s - 1e-9 && frame.time_s <= window.end_s + 1e-9)
      run.envelopeOfX.include(frame.nodeX_m, frame.nodeZ_m);
    return run.analysis(frame);
  })};
  const RecordedRun recorded = study::recordRun(start, scenePath, dir, consumers, {});
  EXPECT_EQ(recorded.result.status, RunStatus::Completed) << recorded.result.failure;
  run.images = writeRunFigures(scene, start.model, run.analysis, dir / "figures");
  return run;
}

bool hasColumn(const CsvTable& table, std::string_view name) {
  return std::ranges::any_of(table.columns(), [name](const CsvColumn& column) { return column.name == name; });
}

TEST(RunFigures, EveryFigureIsWrittenAndItsCsvHoldsThePlottedData) {
  const auto dir = scratchDir("run_figures");
  const ShortRun run = runFigures(
      "scenes/paper.yaml", {"simulation.duration_s=60", "simulation.analysis_start_s=20", "line.elements=12"}, dir);
  const Model model(run.scene.model);
  const RunAnalysis& analysis = run.analysis;
  ASSERT_EQ(run.images.size(), 10u);  // five figures, PNG and SVG: no plan of a line in its plane
  for (const auto& image : run.images) EXPECT_GT(std::filesystem::file_size(image), 5000u) << image;
  EXPECT_FALSE(std::filesystem::exists(dir / "figures" / "plan.png"));

  // A scene along +X keeps its 2-D profile: X itself, the envelope of X, the columns named x.
  const CsvTable profile = CsvTable::read(dir / "figures" / "profile.csv");
  EXPECT_EQ(profile.numericColumn("x_m"), analysis.meanNodeX_m());
  EXPECT_EQ(profile.numericColumn("z_down_m"), analysis.meanNodeZ_m());
  EXPECT_EQ(profile.numericColumn("x_min_m"), run.envelopeOfX.xMin_m);
  EXPECT_EQ(profile.numericColumn("x_max_m"), run.envelopeOfX.xMax_m);
  EXPECT_EQ(profile.numericColumn("z_max_down_m"), run.envelopeOfX.zMax_down_m);
  EXPECT_EQ(profile.numericColumn("clump")[model.clumpNodes().front()], 1.0);

  const CsvTable coloured = CsvTable::read(dir / "figures" / "tension_profile.csv");
  EXPECT_EQ(coloured.numericColumn("tension_kN"), inKilonewtons(analysis.elementMeanTension_N()));
  std::vector<double> xStart = analysis.meanNodeX_m();
  xStart.pop_back();
  EXPECT_EQ(coloured.numericColumn("x_start_m"), xStart);

  const CsvTable series = CsvTable::read(dir / "figures" / "tension_timeseries.csv");
  EXPECT_EQ(series.numericColumn("time_s"), analysis.time_s());
  EXPECT_EQ(series.numericColumn("top_tension_kN"), inKilonewtons(analysis.topTension_N()));
  EXPECT_EQ(series.numericColumn("anchor_tension_kN"), inKilonewtons(analysis.anchorTension_N()));

  const CsvTable range = CsvTable::read(dir / "figures" / "tension_range.csv");
  EXPECT_EQ(range.numericColumn("min_tension_kN"), inKilonewtons(analysis.elementMinTension_N()));
  EXPECT_EQ(range.numericColumn("max_tension_kN"), inKilonewtons(analysis.elementMaxTension_N()));
  EXPECT_EQ(range.rowCount(), 12u);

  // The watch circle's track is the buoy's over the window; waves and current go to 0°.
  const CsvTable track = CsvTable::read(dir / "figures" / "watch_circle.csv");
  EXPECT_EQ(track.numericColumn("time_s"), analysis.trackTime_s());
  EXPECT_EQ(track.numericColumn("x_north_m"), analysis.trackX_m());
  EXPECT_FALSE(hasColumn(track, "sinker_x_north_m")) << "a fixed anchor has no track";
  EXPECT_EQ(track.columns().size(), 3u);
  const CsvTable watch = CsvTable::read(dir / "figures" / "watch_circle_summary.csv");
  EXPECT_EQ(watch.number(0, watch.columnIndex("wave_towards_deg")), 0.0);
  EXPECT_EQ(watch.number(0, watch.columnIndex("current_towards_deg")), 0.0);

  const CsvTable plane = CsvTable::read(dir / "figures" / "profile_plane.csv");
  EXPECT_EQ(plane.number(0, plane.columnIndex("heading_deg")), 0.0);
  EXPECT_EQ(plane.cell(0, plane.columnIndex("leaves_plane")), "0");
}

// Waves to 0°, a power-law current to 60°: the profiles are drawn in the plane through the
// anchor and the buoy's mean position, in s, with the envelope in s; the watch circle has
// both arrows; a plan comes when the line strays from the plane.
TEST(RunFigures, CrossingSeaIsDrawnInTheBuoysPlane) {
  const auto dir = scratchDir("run_figures_crossing");
  const ShortRun run =
      runFigures("scenes/crossing.yaml", {"simulation.duration_s=150", "simulation.analysis_start_s=100"}, dir);
  const PlaneProfile expected = run.analysis.planeProfile();
  const std::vector<double> meanX = run.analysis.meanNodeX_m(), meanY = run.analysis.meanNodeY_m();
  EXPECT_NEAR(expected.plane.heading_deg(), std::atan2(meanY.front(), meanX.front()) * 180.0 / std::numbers::pi,
              1e-9);
  EXPECT_GT(expected.plane.heading_deg(), 45.0);  // pulled towards the current's 60°
  EXPECT_LT(expected.plane.heading_deg(), 62.0);
  EXPECT_NEAR(expected.along_m.front(), std::hypot(meanX.front(), meanY.front()), 1e-9);

  const CsvTable profile = CsvTable::read(dir / "figures" / "profile.csv");
  EXPECT_FALSE(hasColumn(profile, "x_m"));  // s is not X: the columns say so
  EXPECT_EQ(profile.numericColumn("s_m"), expected.along_m);
  EXPECT_EQ(profile.numericColumn("s_min_m"), expected.envelope.xMin_m);
  EXPECT_EQ(profile.numericColumn("s_max_m"), expected.envelope.xMax_m);
  EXPECT_EQ(profile.numericColumn("z_min_down_m"), expected.envelope.zMin_down_m);
  // The envelope is in s, not in X: the buoy's X is about half its distance from the anchor.
  EXPECT_LT(run.envelopeOfX.xMax_m.front(), 0.7 * expected.envelope.xMin_m.front());
  const CsvTable coloured = CsvTable::read(dir / "figures" / "tension_profile.csv");
  EXPECT_EQ(coloured.number(0, coloured.columnIndex("s_start_m")), expected.along_m.front());

  const CsvTable watch = CsvTable::read(dir / "figures" / "watch_circle_summary.csv");
  EXPECT_EQ(watch.number(0, watch.columnIndex("wave_towards_deg")), 0.0);
  EXPECT_NEAR(watch.number(0, watch.columnIndex("current_towards_deg")), 60.0, 1e-9);
  EXPECT_NEAR(watch.number(0, watch.columnIndex("mean_bearing_deg")), expected.plane.heading_deg(), 1e-9);

  const std::vector<std::string> names = {"profile", "tension_profile", "tension_timeseries", "tension_range",
                                          "watch_circle"};
  for (const std::string& name : names) {
    EXPECT_TRUE(std::filesystem::exists(dir / "figures" / (name + ".png"))) << name;
    EXPECT_TRUE(std::filesystem::exists(dir / "figures" / (name + ".csv"))) << name;
  }
  EXPECT_EQ(std::filesystem::exists(dir / "figures" / "plan.png"), expected.leavesPlane);
  EXPECT_EQ(run.images.size(), expected.leavesPlane ? 12u : 10u);
}

// A current turning 90° with depth twists the line out of any vertical plane: a plan of
// the mean line, whose CSV holds its nodes and their distances from the plane.
TEST(RunFigures, TwistedLineGetsAPlan) {
  const auto dir = scratchDir("run_figures_twisted");
  const ShortRun run =
      runFigures("scenes/twisted.yaml", {"simulation.duration_s=150", "simulation.analysis_start_s=100"}, dir);
  const PlaneProfile expected = run.analysis.planeProfile();
  EXPECT_TRUE(expected.leavesPlane);
  EXPECT_GT(expected.maxAbsOffPlaneMean_m, 1.0);
  ASSERT_EQ(run.images.size(), 12u);
  const CsvTable plan = CsvTable::read(dir / "figures" / "plan.csv");
  EXPECT_EQ(plan.numericColumn("x_north_m"), run.analysis.meanNodeX_m());
  EXPECT_EQ(plan.numericColumn("y_east_m"), run.analysis.meanNodeY_m());
  EXPECT_EQ(plan.numericColumn("off_plane_m"), expected.offPlane_m);
  const CsvTable plane = CsvTable::read(dir / "figures" / "profile_plane.csv");
  EXPECT_EQ(plane.cell(0, plane.columnIndex("leaves_plane")), "1");
  EXPECT_EQ(plane.number(0, plane.columnIndex("max_abs_off_plane_m")), expected.maxAbsOffPlane_m);
  // The line bows to the right of the plane (towards the seabed current's 90°, east).
  const std::vector<double> off = plan.numericColumn("off_plane_m");
  EXPECT_GT(*std::max_element(off.begin(), off.end()), 1.0);
}

// A sinker dragged towards the buoy (a 100 kg block, mu = 0.2, against the line's ~0.12 kN):
// the watch circle draws its track beside the buoy's, and its CSV holds it, the sinker's
// rows of nodes.csv over the window.
TEST(RunFigures, WatchCircleDrawsASinkersTrack) {
  const auto dir = scratchDir("run_figures_sinker");
  const ShortRun run = runFigures("scenes/paper.yaml",
                                  {"simulation.duration_s=30", "simulation.analysis_start_s=10", "line.elements=12",
                                   "anchor.type=sinker", "anchor.mass_kg=100", "anchor.friction=0.2"},
                                  dir);
  ASSERT_EQ(run.images.size(), 10u);
  const CsvTable nodes = CsvTable::read(dir / "nodes.csv");
  std::vector<double> windowX_m, windowY_m;
  const std::vector<double> time_s = nodes.numericColumn("time");
  const std::vector<double> x_m = nodes.numericColumn("x_12"), y_m = nodes.numericColumn("y_12");
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    if (time_s[i] < 10.0 - 1e-9) continue;
    windowX_m.push_back(x_m[i]);
    windowY_m.push_back(y_m[i]);
  }
  const CsvTable track = CsvTable::read(dir / "figures" / "watch_circle.csv");
  ASSERT_TRUE(hasColumn(track, "sinker_x_north_m"));
  EXPECT_EQ(track.columns()[track.columnIndex("sinker_y_east_m")].unit, "m");
  EXPECT_EQ(track.rowCount(), windowX_m.size());
  const std::vector<double> sinkerX_m = track.numericColumn("sinker_x_north_m");
  const std::vector<double> sinkerY_m = track.numericColumn("sinker_y_east_m");
  ASSERT_EQ(sinkerX_m.size(), windowX_m.size());
  for (std::size_t i = 0; i < sinkerX_m.size(); ++i) {  // nodes.csv has 10 figures
    EXPECT_NEAR(sinkerX_m[i], windowX_m[i], 1e-9 * std::max(1.0, std::abs(windowX_m[i]))) << i;
    EXPECT_NEAR(sinkerY_m[i], windowY_m[i], 1e-9) << i;
  }
  EXPECT_GT(sinkerX_m.back() - sinkerX_m.front(), 0.1) << "dragged towards the buoy (+X) in the window";
  EXPECT_EQ(track.numericColumn("x_north_m"), run.analysis.trackX_m()) << "the buoy's track as before";
}

TEST(RunConditions, DirectionsWhenNotAlongXAndTheSurfaceSpeed) {
  EXPECT_EQ(runConditions(loadScene("scenes/paper.yaml", {})), "H = 1 m, T = 10 s, U = 0.30 m/s, 40 elements");
  EXPECT_EQ(runConditions(loadScene("scenes/crossing.yaml", {})),
            "H = 1 m, T = 10 s towards 0°, U = 0.50 m/s towards 60° (power), 40 elements");
  EXPECT_EQ(runConditions(loadScene("scenes/twisted.yaml", {})),
            "H = 1 m, T = 10 s towards 0°, U = 0.50 m/s towards 0° (table, turning with depth), 40 elements");
  EXPECT_EQ(runConditions(loadScene("scenes/paper.yaml", {"waves.type=none", "current.speed_m_s=0"})),
            "no waves, U = 0.00 m/s, 40 elements");
  EXPECT_EQ(runConditions(loadScene("scenes/paper.yaml", {"waves.type=none", "current.direction_deg=-90"})),
            "no waves, U = 0.30 m/s towards 270°, 40 elements");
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
  options.irregularSeeds = 1;
  const PaperFiguresResult result = writePaperFigures(options);
  EXPECT_EQ(result.runCount, 21u + 3u);  // the sweeps and Table 1's cases, and one JONSWAP seed per case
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
  // Table 1 has the irregular column, its Table 1 max above the regular wave's in the 2 m case.
  const CsvTable table1 = CsvTable::read(dir / "table1.csv");
  const std::vector<double> regular = table1.numericColumn("ours_lbf");
  const std::vector<double> irregular = table1.numericColumn("ours_irregular_lbf");
  ASSERT_EQ(irregular.size(), regular.size());
  EXPECT_GT(irregular[1], regular[1]);  // case 1 (H 2 m), max tension: an irregular sea's largest waves exceed H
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
  EXPECT_TRUE(hasColumn(profiles, "x_m"));   // the paper's runs go along +X: Fig. 6 stays in X
}

}  // namespace
}  // namespace buoysim::app

namespace buoysim::app {
using study::PaperFiguresOptions;
using study::PaperFiguresResult;
using study::writePaperFigures;
namespace {

nlohmann::json readSummary(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// `figures --paper SCENE`: every run of the figures and tables is that system, the Table 1
// cases at their own wave height and current.
TEST(PaperFigures, AnotherSceneRunsInEveryFigureAndTable) {
  const auto dir = scratchDir("paper_scene");
  PaperFiguresOptions options;
  options.outputDir = dir;
  options.scenePath = "scenes/paper_identified.yaml";
  options.overrides = {"simulation.duration_s=60", "simulation.analysis_start_s=30", "line.elements=10",
                       "buoy.mass_kg=777"};
  options.irregularSeeds = 1;  // and one JONSWAP run per Table 1 case
  const PaperFiguresResult result = writePaperFigures(options);
  EXPECT_EQ(result.runCount, 24u);
  EXPECT_EQ(result.failedRuns, 0u);
  const nlohmann::json table1 = readSummary(dir / "table1" / "table1_h2_u030" / "summary.json");
  EXPECT_EQ(table1["scene_file"], "scenes/paper_identified.yaml");
  EXPECT_EQ(table1["parameters"]["buoy"]["mass_kg"], 777.0);
  EXPECT_EQ(table1["parameters"]["waves"]["height_m"], 2.0);
  EXPECT_EQ(table1["parameters"]["current"]["speed_m_s"], 0.3);
  const nlohmann::json irregular = readSummary(dir / "table1" / "table1_h2_u030_jonswap_seed1" / "summary.json");
  EXPECT_EQ(irregular["parameters"]["buoy"]["mass_kg"], 777.0);
  EXPECT_EQ(irregular["parameters"]["waves"]["type"], "jonswap");
  const nlohmann::json fig7 = readSummary(dir / "fig7_current" / "runs" / "run_005" / "summary.json");
  EXPECT_EQ(fig7["parameters"]["buoy"]["mass_kg"], 777.0);
  EXPECT_EQ(fig7["parameters"]["current"]["speed_m_s"], 3.0);
  EXPECT_EQ(fig7["parameters"]["line"]["segments"][0]["length_m"],
            loadScene("scenes/paper_identified.yaml").model.line.segments[0].length_m);
}

}  // namespace
}  // namespace buoysim::app
