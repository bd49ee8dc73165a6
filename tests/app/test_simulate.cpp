// The simulate pipeline end to end: outputs, their format, and determinism; a sinker's
// columns, summary and printout checked against the files and the statics' own balance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/run_printout.hpp"
#include "app/simulate_command.hpp"
#include "study/peaks_between_samples.hpp"
#include "study/recorded_run.hpp"
#include "study/run_start.hpp"
#include "core/model/model.hpp"
#include "core/statics/statics.hpp"
#include "scene/scene_loader.hpp"

namespace buoysim::app {

using study::RecordedRun;
namespace {

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct ShortRun {
  std::filesystem::path dir;
  RecordedRun run;
};

ShortRun runScene(const std::string& path, const std::string& tag, std::vector<std::string> overrides = {}) {
  overrides.push_back("simulation.duration_s=30");
  overrides.push_back("simulation.analysis_start_s=10");
  const SceneDef scene = loadScene(path, overrides);
  const study::RunStart start(scene);
  ShortRun result;
  result.dir = std::filesystem::temp_directory_path() / ("buoysim_test_simulate_" + tag);
  std::filesystem::remove_all(result.dir);
  result.run = study::recordRun(start, path, result.dir, {}, {});
  return result;
}

ShortRun runPaperScene(const std::string& tag, std::vector<std::string> overrides = {}) {
  return runScene("scenes/paper.yaml", tag, std::move(overrides));
}

std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

TEST(Simulate, TwoRunsOfTheSameSceneWriteByteIdenticalCsv) {
  const ShortRun first = runPaperScene("a");
  const ShortRun second = runPaperScene("b");
  ASSERT_EQ(first.run.result.status, RunStatus::Completed) << first.run.result.failure;
  for (const char* file : {"timeseries.csv", "nodes.csv"}) {
    const std::string a = readFile(first.dir / file);
    EXPECT_GT(a.size(), 1000u) << file;
    EXPECT_EQ(a, readFile(second.dir / file)) << file << " differs between two runs";
  }
}

TEST(Simulate, TimeseriesHasHeaderUnitsAndEvenlySpacedRows) {
  const ShortRun run = runPaperScene("format");
  std::ifstream in(run.dir / "timeseries.csv");
  std::string header, units, line;
  std::getline(in, header);
  std::getline(in, units);
  EXPECT_EQ(header, "time,buoy_x,buoy_y,buoy_z_down,buoy_draft,surface_elevation,top_tension,anchor_tension");
  EXPECT_EQ(units, "s,m,m,m,m,m,N,N");
  int rows = 0;
  double lastTime = -1.0;
  while (std::getline(in, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    EXPECT_NEAR(t, rows * 0.1, 1e-9);
    EXPECT_EQ(line.find("nan"), std::string::npos);
    lastTime = t;
    ++rows;
  }
  EXPECT_EQ(rows, 301);  // 0 .. 30 s at 10 Hz
  EXPECT_NEAR(lastTime, 30.0, 1e-9);
}

// A prescribed top is no buoy: its columns name the fairlead, and there is no draft.
TEST(Simulate, PrescribedTopTimeseriesNamesTheFairlead) {
  const ShortRun run = runScene("scenes/fairlead_airy.yaml", "fairlead");
  ASSERT_EQ(run.run.result.status, RunStatus::Completed) << run.run.result.failure;
  std::ifstream in(run.dir / "timeseries.csv");
  std::string header, units, row;
  std::getline(in, header);
  std::getline(in, units);
  std::getline(in, row);
  EXPECT_EQ(header,
            "time,fairlead_x,fairlead_y,fairlead_z_down,surface_elevation,top_tension,anchor_tension,fairlead_fx,"
            "fairlead_fy,fairlead_fz_down");
  EXPECT_EQ(units, "s,m,m,m,m,N,N,N,N,N");
  const std::vector<std::string> first = csvFields(row);
  ASSERT_EQ(first.size(), 10u);
  EXPECT_NEAR(std::stod(first[1]), 34.0, 0.6);  // the fairlead's mean x, within the wave's orbit
  EXPECT_GT(std::stod(first[5]), 0.0);          // the line pulls on it
}

TEST(Simulate, SummaryReportsTopTensionStatisticsInBothUnits) {
  const ShortRun run = runPaperScene("summary");
  const nlohmann::json summary = nlohmann::json::parse(readFile(run.dir / "summary.json"));
  EXPECT_EQ(summary["run"]["status"], "completed");
  const auto& top = summary["top_tension"];
  EXPECT_EQ(top["samples"], 201);  // 10 .. 30 s
  EXPECT_NEAR(top["mean_lbf"].get<double>() * 4.44822, top["mean_N"].get<double>(), 1e-6 * top["mean_N"].get<double>());
  EXPECT_LE(top["min_N"].get<double>(), top["mean_N"].get<double>());
  EXPECT_GE(top["max_N"].get<double>(), top["mean_N"].get<double>());
  EXPECT_TRUE(summary["statics"]["converged"].get<bool>());
  EXPECT_EQ(summary["parameters"]["current"]["speed_m_s"], 0.3);
}

TEST(Simulate, ElementTensionsAreWrittenOnRequest) {
  const ShortRun run = runPaperScene("elements", {"simulation.element_tensions=true"});
  std::ifstream in(run.dir / "timeseries.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_NE(header.find("tension_e0,"), std::string::npos);
  EXPECT_NE(header.find("tension_e39"), std::string::npos);
}

// A CSV with a header and a units line, its data as numbers, columns by name.
struct Table {
  std::vector<std::string> names, units;
  std::vector<std::vector<double>> rows;

  std::size_t index(const std::string& name) const {
    const auto found = std::find(names.begin(), names.end(), name);
    EXPECT_NE(found, names.end()) << "no column " << name;
    return static_cast<std::size_t>(found - names.begin());
  }
  std::vector<double> column(const std::string& name) const {
    const std::size_t c = index(name);
    std::vector<double> values;
    for (const auto& row : rows) values.push_back(row.at(c));
    return values;
  }
};

Table readTable(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  Table table;
  std::getline(in, line);
  table.names = csvFields(line);
  std::getline(in, line);
  table.units = csvFields(line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const std::string& field : csvFields(line)) row.push_back(std::stod(field));
    table.rows.push_back(std::move(row));
  }
  return table;
}

nlohmann::json readSummary(const ShortRun& run) {
  return nlohmann::json::parse(readFile(run.dir / "summary.json"));
}

// A 2 t concrete block (N ~ 11.4 kN, mu N ~ 8 kN) under the paper's line, which pulls it with
// ~0.12 kN: it holds. A 100 kg one with mu = 0.2 (mu N ~ 0.1 kN) is dragged.
const std::vector<std::string> kHeldSinker = {"anchor.type=sinker", "anchor.mass_kg=2000", "anchor.friction=0.7"};
const std::vector<std::string> kDraggedSinker = {"anchor.type=sinker", "anchor.mass_kg=100", "anchor.friction=0.2"};

const std::vector<std::string> kSinkerColumns = {"sinker_x", "sinker_y", "sinker_z_down", "sinker_drag_distance",
                                                 "sinker_bed_force"};

// The sinker (the last node) of every row of nodes.csv, and its largest horizontal distance
// from a place.
struct NodesTrack {
  std::vector<double> x_m, y_m, z_m;
  double maxDistanceFrom(double x0_m, double y0_m) const {
    double largest_m = 0.0;
    for (std::size_t i = 0; i < x_m.size(); ++i)
      largest_m = std::max(largest_m, std::hypot(x_m[i] - x0_m, y_m[i] - y0_m));
    return largest_m;
  }
};
NodesTrack lastNodeOf(const Table& nodes, int lastNode) {
  return {nodes.column(fmt::format("x_{}", lastNode)), nodes.column(fmt::format("y_{}", lastNode)),
          nodes.column(fmt::format("z_down_{}", lastNode))};
}

TEST(Simulate, FixedAnchorWritesNoSinkerColumnsOrKeys) {
  const ShortRun run = runPaperScene("fixed_anchor");
  const Table series = readTable(run.dir / "timeseries.csv");
  for (const std::string& name : series.names) EXPECT_EQ(name.find("sinker"), std::string::npos) << name;
  const nlohmann::json summary = readSummary(run);
  EXPECT_FALSE(summary.contains("sinker"));
  EXPECT_FALSE(summary["statics"].contains("sinker"));
  EXPECT_EQ(summary["statics"].dump().find("sinker"), std::string::npos);
}

// Held far below mu N: not a millimetre of drag, never off the bed, and only the bed spring's
// give (~1 mm for 0.1 kN on its 1e5 N/m) as the waves tug.
TEST(Simulate, HeldSinkerWritesItsColumnsAndStaysPut) {
  const ShortRun run = runPaperScene("sinker_held", kHeldSinker);
  ASSERT_EQ(run.run.result.status, RunStatus::Completed) << run.run.result.failure;
  const Table series = readTable(run.dir / "timeseries.csv");
  const std::vector<std::string> tail(series.names.end() - 5, series.names.end());
  EXPECT_EQ(tail, kSinkerColumns) << "after the fixed columns";
  EXPECT_EQ(std::vector<std::string>(series.units.end() - 5, series.units.end()),
            (std::vector<std::string>{"m", "m", "m", "m", "N"}));
  ASSERT_EQ(series.rows.size(), 301u);

  const SceneDef scene = loadScene("scenes/paper.yaml", kHeldSinker);
  const Model model(scene.model);
  const StaticsResult statics = solveStatics(model);
  const Frame& rest = statics.frame;
  const Table nodes = readTable(run.dir / "nodes.csv");
  const NodesTrack sinker = lastNodeOf(nodes, model.sinkerNode());
  // The columns are the sinker's: nodes.csv's last node.
  EXPECT_EQ(series.column("sinker_x"), sinker.x_m);
  EXPECT_EQ(series.column("sinker_z_down"), sinker.z_m);
  for (double drag_m : series.column("sinker_drag_distance")) ASSERT_EQ(drag_m, 0.0);
  for (double bed_N : series.column("sinker_bed_force")) ASSERT_GT(bed_N, 10.0e3);
  for (double z_m : sinker.z_m) ASSERT_GT(z_m, model.anchor_m.z()) << "pressed into the bed";

  const nlohmann::json s = readSummary(run)["sinker"];
  EXPECT_EQ(s["drag_distance_m"].get<double>(), 0.0);
  EXPECT_EQ(s["window_drag_distance_m"].get<double>(), 0.0);
  EXPECT_EQ(s["samples"].get<long>(), 201);
  EXPECT_EQ(s["lifted_fraction"].get<double>(), 0.0);
  const double maxDisplacement_m = s["max_displacement_m"].get<double>();
  EXPECT_GT(maxDisplacement_m, 1.0e-5) << "the waves tug it";
  EXPECT_LT(maxDisplacement_m, 3.0e-3);
  // From its static place, not from the anchor's point: the CSV's 10 figures.
  EXPECT_NEAR(maxDisplacement_m, sinker.maxDistanceFrom(rest.nodeX_m.back(), rest.nodeY_m.back()), 1e-11);
  EXPECT_GT(std::abs(maxDisplacement_m - sinker.maxDistanceFrom(model.anchor_m.x(), model.anchor_m.y())), 1e-4);
  const std::vector<double> last = nodes.rows.back();
  ASSERT_EQ(s["final_position_m"].size(), 3u);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(s["final_position_m"][k].get<double>(), last.at(1 + 3 * model.sinkerNode() + k), 1e-8) << k;
  EXPECT_TRUE(readSummary(run)["statics"]["sinker"]["holds"].get<bool>());
}

// The statics' holding against the line's own balance, on the steel wire (no drag on the
// line: the bottom element's tension alone pulls the block): the pull is its horizontal
// part, N is the block's weight and half the element's, less its vertical part.
TEST(Simulate, SinkerStaticsBalanceTheBottomElementsTension) {
  const std::vector<std::string> overrides = {"anchor.type=sinker", "anchor.mass_kg=1000", "anchor.friction=0.6",
                                              "simulation.duration_s=2", "simulation.analysis_start_s=1"};
  const ShortRun run = runScene("scenes/linear_wire.yaml", "sinker_wire", overrides);
  ASSERT_EQ(run.run.result.status, RunStatus::Completed) << run.run.result.failure;
  const Model model(loadScene("scenes/linear_wire.yaml", overrides).model);
  const Frame& rest = solveStatics(model).frame;
  const int n = model.elementCount();
  const double dx = rest.nodeX_m[n] - rest.nodeX_m[n - 1], dy = rest.nodeY_m[n] - rest.nodeY_m[n - 1];
  const double dz = rest.nodeZ_m[n] - rest.nodeZ_m[n - 1];
  const double tension_N = rest.elementTension_N.back();
  const double length_m = std::hypot(dx, dy, dz);
  const double horizontal_N = tension_N * std::hypot(dx, dy) / length_m;
  const double upward_N = tension_N * dz / length_m;  // the block below the node above it
  ASSERT_GT(horizontal_N, 100.0);

  const nlohmann::json summary = readSummary(run);
  const nlohmann::json holding = summary["statics"]["sinker"];
  const double pull_N = holding["pull_N"].get<double>(), bed_N = holding["bed_force_N"].get<double>();
  EXPECT_NEAR(pull_N, horizontal_N, 1e-6 * horizontal_N);
  EXPECT_NEAR(bed_N, model.sinker.netWeight_N + 0.5 * model.netWeight_N.back() - upward_N, 1e-6 * bed_N);
  EXPECT_NEAR(holding["capacity_N"].get<double>(), 0.6 * bed_N, 1e-9 * bed_N);
  EXPECT_TRUE(holding["holds"].get<bool>());
  EXPECT_FALSE(summary["sinker"].contains("statics")) << "the holding is written once, with the statics";
  // The first row is the statics: the bed pushes as hard.
  const Table series = readTable(run.dir / "timeseries.csv");
  EXPECT_NEAR(series.rows.front().at(series.index("sinker_bed_force")), bed_N, 1e-8 * bed_N);
  EXPECT_EQ(summary["sinker"]["lifted_fraction"].get<double>(), 0.0);
}

// Pulled past mu N, the block slides with each wave: its drag distance only grows, summary.json
// reports the last row's and the part since the window opened, and it ends about as far from
// its static place as it slid (the bed spring's give aside).
TEST(Simulate, DraggedSinkerReportsItsDragDistance) {
  const ShortRun run = runPaperScene("sinker_dragged", kDraggedSinker);
  ASSERT_EQ(run.run.result.status, RunStatus::Completed) << run.run.result.failure;
  const nlohmann::json s = readSummary(run)["sinker"];
  const nlohmann::json holding = readSummary(run)["statics"]["sinker"];
  EXPECT_FALSE(holding["holds"].get<bool>());
  EXPECT_GT(holding["pull_N"].get<double>(), holding["capacity_N"].get<double>());

  const Table series = readTable(run.dir / "timeseries.csv");
  const std::vector<double> time_s = series.column("time"), drag_m = series.column("sinker_drag_distance");
  EXPECT_EQ(drag_m.front(), 0.0) << "at the start it has not been dragged yet";
  EXPECT_TRUE(std::is_sorted(drag_m.begin(), drag_m.end())) << "a distance slid only grows";
  const double windowStart_m = drag_m.at(100);  // t = 10 s, the window's first sample
  ASSERT_NEAR(time_s.at(100), 10.0, 1e-9);
  EXPECT_GT(drag_m.back(), 0.5);
  EXPECT_NEAR(s["drag_distance_m"].get<double>(), drag_m.back(), 1e-9 * drag_m.back());
  EXPECT_NEAR(s["window_drag_distance_m"].get<double>(), drag_m.back() - windowStart_m, 1e-9 * drag_m.back());
  EXPECT_GT(windowStart_m, 0.0);

  const Model model(loadScene("scenes/paper.yaml", kDraggedSinker).model);
  const Frame& rest = solveStatics(model).frame;
  const NodesTrack sinker = lastNodeOf(readTable(run.dir / "nodes.csv"), model.sinkerNode());
  const double maxDisplacement_m = s["max_displacement_m"].get<double>();
  EXPECT_NEAR(maxDisplacement_m, sinker.maxDistanceFrom(rest.nodeX_m.back(), rest.nodeY_m.back()), 1e-9);
  // Dragged along +X, towards the buoy: the slip less a few millimetres of spring.
  EXPECT_NEAR(maxDisplacement_m, drag_m.back(), 0.01);
  EXPECT_GT(s["final_position_m"][0].get<double>(), 0.5);
}

std::string printed(const std::function<void()>& print) {
  testing::internal::CaptureStdout();
  print();
  std::fflush(stdout);
  return testing::internal::GetCapturedStdout();
}

TEST(Simulate, PrintoutSaysWhetherTheSinkerHoldsAndHowFarItWasDragged) {
  for (const auto& overrides : {kHeldSinker, kDraggedSinker}) {
    const ShortRun run = runPaperScene("sinker_printout", overrides);
    const SceneDef scene = loadScene("scenes/paper.yaml", overrides);
    const Model model(scene.model);
    const StaticsResult statics = solveStatics(model);
    const SinkerHolding& holding = statics.sinker.value();
    const std::string text = printed([&] { printStatics(scene, model, statics); });
    // Three decimals below 1 kN (the pulls, and all of the dragged block's); the held block's
    // 7.95 kN of capacity under 11.4 kN with fewer.
    const auto kN = [](double force_N) { return fmt::format("{:.3f} kN", force_N / 1000.0); };
    const std::string expected =
        holding.holds ? fmt::format("  sinker: holds, pull {} of its {:.2f} kN friction capacity (mu N, N = {:.1f} kN)",
                                    kN(holding.pull_N), holding.capacity_N / 1000.0, holding.bedForce_N / 1000.0)
                      : fmt::format("  sinker: would drag: pull {} exceeds its friction capacity {} by {} (mu N, N = {})",
                                    kN(holding.pull_N), kN(holding.capacity_N),
                                    kN(holding.pull_N - holding.capacity_N), kN(holding.bedForce_N));
    EXPECT_NE(text.find(expected), std::string::npos) << text;

    const nlohmann::json summary = readSummary(run);
    const std::string end = printed([&] { printRunSummary(scene, summary, run.dir); });
    const nlohmann::json& s = summary["sinker"];
    EXPECT_NE(end.find(fmt::format("  sinker: dragged {:.3g} m over the run ({:.3g} m in the analysis window), at most "
                                   "{:.3g} m from its static place",
                                   s["drag_distance_m"].get<double>(), s["window_drag_distance_m"].get<double>(),
                                   s["max_displacement_m"].get<double>())),
              std::string::npos)
        << end;
  }
  const ShortRun fixed = runPaperScene("fixed_printout");
  const SceneDef scene = loadScene("scenes/paper.yaml", {});
  const Model model(scene.model);
  EXPECT_EQ(printed([&] { printStatics(scene, model, solveStatics(model)); }).find("sinker"), std::string::npos);
  EXPECT_EQ(printed([&] { printRunSummary(scene, readSummary(fixed), fixed.dir); }).find("sinker"), std::string::npos);
}

// A prescribed top on a circle (snap_chain, coarse and short): summary.json's fairlead_force
// carries the largest |F| in each whole period of the motion inside the window and their mean,
// as timeseries.csv's fairlead columns give them; the partial period at the window's start
// (3-5 s) is left out. The printout gives the mean in one line. A top whose motion is not a
// sinusoid (airy_particle) has no cycle keys.
TEST(Simulate, PeriodicTopReportsTheFairleadForcesCycleMaxima) {
  const std::string path = "scenes/snap_chain.yaml";
  const SceneDef scene =
      loadScene(path, {"line.elements=12", "simulation.duration_s=10", "simulation.analysis_start_s=3"});
  ShortRun run;
  run.dir = std::filesystem::temp_directory_path() / "buoysim_test_simulate_cycle_maxima";
  std::filesystem::remove_all(run.dir);
  run.run = study::recordRun(study::RunStart(scene), path, run.dir, {}, {});
  ASSERT_EQ(run.run.result.status, RunStatus::Completed) << run.run.result.failure;
  const nlohmann::json summary = readSummary(run);
  const nlohmann::json& fairlead = summary["fairlead_force"];
  ASSERT_TRUE(fairlead.contains("cycle_maxima_N")) << fairlead.dump(2);
  EXPECT_EQ(fairlead["cycle_period_s"].get<double>(), 2.5);

  // The whole periods of the window are [5, 7.5) and [7.5, 10): the largest |F| of each.
  const Table table = readTable(run.dir / "timeseries.csv");
  const std::vector<double> t = table.column("time"), fx = table.column("fairlead_fx"),
                            fy = table.column("fairlead_fy"), fz = table.column("fairlead_fz_down");
  std::vector<double> expected(2, 0.0);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < 5.0 - 1e-9 || t[i] >= 10.0 - 1e-9) continue;
    double& largest = expected[t[i] < 7.5 - 1e-9 ? 0 : 1];
    largest = std::max(largest, std::hypot(fx[i], fy[i], fz[i]));
  }
  const auto maxima = fairlead["cycle_maxima_N"].get<std::vector<double>>();
  ASSERT_EQ(maxima.size(), 2u);
  for (std::size_t c = 0; c < 2; ++c) {
    EXPECT_GT(expected[c], 0.0);
    EXPECT_NEAR(maxima[c], expected[c], 1e-8 * expected[c]) << c;  // the CSV's 10 digits
  }
  const double mean_N = fairlead["mean_cycle_maximum_N"].get<double>();
  EXPECT_NEAR(mean_N, 0.5 * (expected[0] + expected[1]), 1e-8 * mean_N);
  EXPECT_EQ(fairlead["cycle_maxima_time_s"].size(), 2u);
  EXPECT_LE(*std::max_element(maxima.begin(), maxima.end()), fairlead["magnitude"]["max_N"].get<double>());

  const std::string text = printed([&] { printRunSummary(scene, summary, run.dir); });
  EXPECT_NE(text.find(fmt::format("  fairlead load: mean of the 2 cycle maxima (period 2.5 s) {:.1f} N", mean_N)),
            std::string::npos)
      << text;

  const std::string airyPath = "scenes/fairlead_airy.yaml";
  const SceneDef airy = loadScene(airyPath, {"simulation.duration_s=4", "simulation.analysis_start_s=1"});
  const study::RecordedRun airyRun = study::recordRun(study::RunStart(airy), airyPath, {}, {}, {});
  ASSERT_TRUE(airyRun.summary["fairlead_force"].is_object());
  EXPECT_FALSE(airyRun.summary["fairlead_force"].contains("cycle_maxima_N"));
}

// A load's peaks between the samples: missedPeakWarning on numbers whose answers are known.
TEST(PeaksBetweenSamples, AWarningNamesWhatTheSamplesMissedBeyondOnePercent) {
  RunningStatistics samples;
  for (double v : {5.0, 60.0, 100.0}) samples.add(v);
  LoadPeaks steps;
  EXPECT_FALSE(study::missedPeakWarning("top tension", samples, steps, 0.1)) << "no steps, no verdict";
  steps.add(1.0, 100.9);
  steps.add(2.0, 4.5);
  EXPECT_FALSE(study::missedPeakWarning("top tension", samples, steps, 0.1)) << "0.9 % and 0.5 N are within 1 %";
  steps.add(3.0, 101.5);
  const auto high = study::missedPeakWarning("top tension", samples, steps, 0.1);
  ASSERT_TRUE(high);
  EXPECT_NE(high->find("top tension"), std::string::npos) << *high;
  EXPECT_NE(high->find("it reaches 101.5 N at t = 3.000 s, 1.5 % above the sampled maximum of 100.0 N"),
            std::string::npos) << *high;
  EXPECT_NE(high->find("(now 0.1 s)"), std::string::npos) << *high;
  EXPECT_EQ(high->find("falls to"), std::string::npos) << *high;
  steps.add(4.0, 2.0);  // 3 N below the sampled 5 N: 3 % of the maximum
  const auto both = study::missedPeakWarning("anchor tension", samples, steps, 0.5);
  ASSERT_TRUE(both);
  EXPECT_NE(both->find("; it falls to 2.0 N at t = 4.000 s, 3.0 N below the sampled minimum of 5.0 N"),
            std::string::npos) << *both;

  RunningStatistics slack;  // every sample slack, a snatch between two of them
  for (int k = 0; k < 3; ++k) slack.add(0.0);
  LoadPeaks snatch;
  snatch.add(1.0, 0.0);
  snatch.add(1.5, 40.0);
  const auto between = study::missedPeakWarning("top tension", slack, snatch, 0.1);
  ASSERT_TRUE(between);
  EXPECT_NE(between->find("it reaches 40.0 N at t = 1.500 s where every sample is 0"), std::string::npos) << *between;
  EXPECT_EQ(between->find("inf"), std::string::npos) << *between;
}

// snap_chain at 12 elements: sampled every 0.25 s its snatches' peaks fall between the samples
// and summary.json warns, with the steps' peak among the top tension's keys (above the sampled
// maximum, at a time inside the window); sampled every 2 ms the same steps' peak is caught
// within 1 %, and there is no warning.
TEST(Simulate, SummarySaysWhenTheSamplesMissTheSnatchesPeaks) {
  const auto run = [](double outputInterval_s, const std::string& tag) {
    const std::string path = "scenes/snap_chain.yaml";
    const SceneDef scene = loadScene(path, {"line.elements=12", "simulation.duration_s=10",
                                            "simulation.analysis_start_s=5",
                                            fmt::format("simulation.output_dt_s={}", outputInterval_s)});
    ShortRun result;
    result.dir = std::filesystem::temp_directory_path() / ("buoysim_test_simulate_peaks_" + tag);
    std::filesystem::remove_all(result.dir);
    result.run = study::recordRun(study::RunStart(scene), path, result.dir, {}, {});
    EXPECT_EQ(result.run.result.status, RunStatus::Completed) << result.run.result.failure;
    return readSummary(result);
  };
  const nlohmann::json coarse = run(0.25, "coarse"), dense = run(0.002, "dense");
  const auto missed = [](const nlohmann::json& summary) {
    for (const auto& w : summary["warnings"])
      if (w.get<std::string>().find("the output samples miss the top tension") != std::string::npos) return true;
    return false;
  };
  const nlohmann::json& top = coarse["top_tension"];
  const double peak_N = top["max_at_steps_N"].get<double>();
  EXPECT_TRUE(missed(coarse)) << coarse["warnings"].dump(2);
  EXPECT_GT(peak_N, 1.01 * top["max_N"].get<double>());
  EXPECT_GE(top["max_at_steps_time_s"].get<double>(), 5.0);
  EXPECT_LE(top["max_at_steps_time_s"].get<double>(), 10.0);
  EXPECT_EQ(dense["top_tension"]["max_at_steps_N"].get<double>(), peak_N) << "the steps do not depend on the outputs";
  EXPECT_FALSE(missed(dense)) << dense["warnings"].dump(2);
  EXPECT_NEAR(dense["top_tension"]["max_N"].get<double>(), peak_N, 0.01 * peak_N);
  EXPECT_TRUE(coarse["anchor_tension"].contains("max_at_steps_N"));

  const SceneDef scene = loadScene("scenes/snap_chain.yaml", {});
  const std::string text = printed([&] { printRunSummary(scene, coarse, "out"); });
  EXPECT_NE(text.find(fmt::format("    at the integrator's steps: max {:.1f} N (t = {:.2f} s)", peak_N,
                                  top["max_at_steps_time_s"].get<double>())),
            std::string::npos) << text;
  EXPECT_NE(text.find("  WARNING: the output samples miss the top tension between them"), std::string::npos) << text;
}

}  // namespace
}  // namespace buoysim::app
