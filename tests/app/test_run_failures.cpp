// Runs that do not complete: a diverging state, a collapsing step size, SIGINT and SIGTERM.
// Each stops with a message saying where and when, keeps the samples written so far as
// valid CSV, marks summary.json and exits non-zero.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "process_runner.hpp"

namespace buoysim::app {
namespace {

namespace fs = std::filesystem;
using test::buoysimExecutable;
using test::readFile;
using test::runProcess;

std::vector<std::string> simulateInto(const fs::path& outputDir, const std::vector<std::string>& sets) {
  std::vector<std::string> extra;
  for (const std::string& set : sets) extra.insert(extra.end(), {"--set", set});
  return test::simulatePaperInto(outputDir, 5.0, extra);
}

// The data rows of a CSV in the project's convention, after checking its shape: a header,
// a units line of the same width, rows of finite numbers, increasing times.
std::vector<std::vector<double>> validCsvRows(const fs::path& path) {
  std::istringstream lines(readFile(path));
  std::string header, units;
  std::getline(lines, header);
  std::getline(lines, units);
  const auto width = [](const std::string& line) { return std::count(line.begin(), line.end(), ',') + 1; };
  EXPECT_EQ(header.rfind("time,", 0), 0u) << path;
  EXPECT_EQ(width(units), width(header)) << path;
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(lines, line);) {
    EXPECT_EQ(width(line), width(header)) << path << ": " << line;
    std::vector<double> row;
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) {
      row.push_back(std::stod(field));
      EXPECT_TRUE(std::isfinite(row.back())) << path << ": " << line;
    }
    if (!rows.empty()) {
      EXPECT_GT(row.front(), rows.back().front()) << path;
    }
    rows.push_back(std::move(row));
  }
  EXPECT_EQ(readFile(path).back(), '\n') << path << " ends in a partial line";
  return rows;
}

nlohmann::json summaryOf(const fs::path& dir) { return nlohmann::json::parse(readFile(dir / "summary.json")); }

TEST(Divergence, AbsurdStateStopsWithTheElementTimeAndQuantity) {
  const fs::path out = test::freshTestDirectory() / "run";
  // A 30 m/s current stretches the rope past 100 % within the first step.
  const auto result = runProcess(simulateInto(out, {"current.speed_m_s=30"}));
  EXPECT_EQ(result.exitCode, 1);
  const std::regex message(R"(buoysim: error: the run failed: diverged at t = [0-9.]+ s: element [0-9]+ \(nodes [0-9]+-[0-9]+\) has strain [0-9.e+]+)");
  EXPECT_TRUE(std::regex_search(result.err, message)) << result.err;
  EXPECT_GE(validCsvRows(out / "timeseries.csv").size(), 1u);
  EXPECT_GE(validCsvRows(out / "nodes.csv").size(), 1u);
  const nlohmann::json summary = summaryOf(out);
  EXPECT_EQ(summary["run"]["status"], "failed");
  EXPECT_EQ(summary["run"]["failure"].get<std::string>().rfind("diverged at t = ", 0), 0u);
  EXPECT_GT(summary["run"]["end_time_s"].get<double>(), 0.0);  // when it diverged, not 0
  EXPECT_LT(summary["run"]["end_time_s"].get<double>(), 5.0);
}

TEST(Divergence, StepSizeBelowTheFloorStopsWithAClearMessage) {
  const fs::path out = test::freshTestDirectory() / "run";
  // The explicit method needs ~4 ms steps on the rope's axial modes; 10 ms is not allowed.
  const auto result = runProcess(
      simulateInto(out, {"simulation.integrator.method=dopri5", "simulation.integrator.min_step_s=0.01"}));
  EXPECT_EQ(result.exitCode, 1);
  const std::regex message(R"(the run failed: Dormand-Prince 5\(4\): step size [0-9.e-]+ s fell below the minimum 0\.01 s at t = [0-9.e-]+ s)");
  EXPECT_TRUE(std::regex_search(result.err, message)) << result.err;
  validCsvRows(out / "timeseries.csv");
  EXPECT_EQ(summaryOf(out)["run"]["status"], "failed");
}

TEST(Divergence, ImplicitStepCollapseKeepsTheSamplesWrittenSoFar) {
  const fs::path out = test::freshTestDirectory() / "run";
  // Damping this large makes the Newton iteration fail as the step shrinks to its floor.
  const auto result = runProcess(simulateInto(out, {"line.segments[0].damping_Ns=1e12"}));
  EXPECT_EQ(result.exitCode, 1);
  EXPECT_NE(result.err.find("the run failed: CVODE BDF: "), std::string::npos) << result.err;
  const nlohmann::json summary = summaryOf(out);
  EXPECT_EQ(summary["run"]["status"], "failed");
  const auto rows = validCsvRows(out / "timeseries.csv");
  ASSERT_GE(rows.size(), 2u);
  EXPECT_LE(rows.back().front(), summary["run"]["end_time_s"].get<double>());
  EXPECT_EQ(validCsvRows(out / "nodes.csv").size(), rows.size());
}

// The test hook raises the signal after the 5th frame, at t = 0.4 s: that frame is
// written, no later one.
void expectInterruptedAfterFiveFrames(const char* signal, int exitCode) {
  const fs::path out = test::freshTestDirectory() / "run";
  test::ProcessOptions options;
  options.environment = {"BUOYSIM_TEST_RAISE_SIGNAL_AFTER_FRAMES=5", std::string("BUOYSIM_TEST_RAISE_SIGNAL=") + signal};
  const auto result = runProcess(simulateInto(out, {}), options);
  EXPECT_EQ(result.exitCode, exitCode) << result.err;
  EXPECT_NE(result.err.find("buoysim: interrupted at t = 0.40 s"), std::string::npos) << result.err;
  const auto rows = validCsvRows(out / "timeseries.csv");
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_DOUBLE_EQ(rows.back().front(), 0.4);
  EXPECT_EQ(validCsvRows(out / "nodes.csv").size(), 5u);
  const nlohmann::json summary = summaryOf(out);
  EXPECT_EQ(summary["run"]["status"], "interrupted");
  EXPECT_DOUBLE_EQ(summary["run"]["end_time_s"].get<double>(), 0.4);
  EXPECT_EQ(summary["top_tension"]["samples"], 5);
}

TEST(Interrupt, SigintFinishesTheFrameCommitsTheOutputsAndExits130) { expectInterruptedAfterFiveFrames("INT", 130); }

TEST(Interrupt, SigtermFinishesTheFrameCommitsTheOutputsAndExits143) { expectInterruptedAfterFiveFrames("TERM", 143); }

TEST(Interrupt, MalformedTestHookIsBadInput) {
  test::ProcessOptions options;
  options.environment = {"BUOYSIM_TEST_RAISE_SIGNAL_AFTER_FRAMES=five"};
  const auto result = runProcess(simulateInto(test::freshTestDirectory() / "run", {}), options);
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("BUOYSIM_TEST_RAISE_SIGNAL_AFTER_FRAMES: expected a whole number >= 1, found 'five'"),
            std::string::npos)
      << result.err;
}

}  // namespace
}  // namespace buoysim::app
