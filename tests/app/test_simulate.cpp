// The simulate pipeline end to end: outputs, their format, and determinism.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/simulate_command.hpp"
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

}  // namespace
}  // namespace buoysim::app
