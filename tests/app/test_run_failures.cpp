// Runs that do not complete: a diverging state, a collapsing step size, SIGINT and SIGTERM.
// Each stops with a message saying where and when, keeps the samples written so far as
// valid CSV, marks summary.json and exits non-zero. And runs that never start: a static
// equilibrium the rope cannot carry stops with a message naming the element, exit 1.
#include <gtest/gtest.h>

#include <algorithm>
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

TEST(Divergence, AbsurdStateStopsWithTheNodeTimeAndQuantity) {
  const fs::path out = test::freshTestDirectory() / "run";
  // Tolerances of 100 m and m/s let an explicit method take steps far past its stability
  // limit: within a second a node moves at absurd speed. (BDF2 with the analytic Jacobian
  // stays stable even so; a current strong enough to stretch an element past 100 % is
  // refused by the statics, before any dynamics: see StaticsStrength.)
  const auto result = runProcess(simulateInto(out, {"simulation.integrator.method=cashkarp",
                                                    "simulation.integrator.rtol=100", "simulation.integrator.atol=100"}));
  EXPECT_EQ(result.exitCode, 1);
  const std::regex message(R"(buoysim: error: the run failed: diverged at t = [0-9.]+ s: node [0-9]+ \(arc [0-9.]+ m from the buoy\) has [XYZ] (position|velocity) [-0-9.e+]+ m)");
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

// The issue's case: in a 50 m/s current the statics converge with the buoy 1418 m away on
// an 80 m rope, at 81 x its breaking strength. No dynamics start from there; the files of a
// run are not written, and `statics` reports the same problem, in statics.json too.
constexpr const char* kFiftyMetresPerSecond =
    "buoysim: error: statics: element 39 (nodes 39-40) would carry 8.13e+06 N = 81.3 x its breaking strength "
    "B_s = 1e+05 N in the current of 50 m/s; no equilibrium within the rope's strength\n";

TEST(StaticsStrength, SimulateStopsAfterAStaticsPastTheBreakingStrength) {
  const fs::path out = test::freshTestDirectory() / "run";
  const auto result = runProcess(simulateInto(out, {"current.speed_m_s=50"}));
  EXPECT_EQ(result.exitCode, 1);
  EXPECT_NE(result.err.find(kFiftyMetresPerSecond), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(out / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(out / "summary.json")) << "a dynamic run started";
}

TEST(StaticsStrength, RenderRefusesItBeforeWritingAnything) {
  const fs::path out = test::freshTestDirectory() / "render";
  const auto result = runProcess({buoysimExecutable(), "render", "scenes/paper.yaml", "-o", out.string(), "--set",
                                  "current.speed_m_s=50"});
  EXPECT_EQ(result.exitCode, 1);
  EXPECT_NE(result.err.find(kFiftyMetresPerSecond), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(StaticsStrength, StaticsReportsItInStaticsJsonAndFails) {
  const fs::path out = test::freshTestDirectory() / "statics";
  const auto result = runProcess({buoysimExecutable(), "statics", "scenes/paper.yaml", "-o", out.string(), "--set",
                                  "current.speed_m_s=50"});
  EXPECT_EQ(result.exitCode, 1);
  EXPECT_NE(result.err.find(kFiftyMetresPerSecond), std::string::npos) << result.err;
  const std::string profile = readFile(out / "statics_profile.csv");
  EXPECT_EQ(std::count(profile.begin(), profile.end(), '\n'), 2 + 41) << "what the solver found is still written";
  const nlohmann::json statics = nlohmann::json::parse(readFile(out / "statics.json"))["statics"];
  EXPECT_EQ(statics["converged"], true);
  const nlohmann::json& problem = statics["problem"];
  ASSERT_TRUE(problem.is_object()) << statics.dump(2);
  EXPECT_EQ(problem["kind"], "past_breaking_strength");
  EXPECT_EQ(problem["element"], 39);
  EXPECT_EQ(problem["nodes"], nlohmann::json::array({39, 40}));
  EXPECT_EQ(problem["breaking_strength_N"], 1.0e5);
  EXPECT_NEAR(problem["utilisation"].get<double>(), 81.3, 0.1);
  EXPECT_EQ(problem["message"].get<std::string>() + "\n", std::string(kFiftyMetresPerSecond).substr(16));
}

TEST(StaticsStrength, SoundStaticsSayNoProblem) {
  const fs::path out = test::freshTestDirectory() / "statics";
  const auto result = runProcess({buoysimExecutable(), "statics", "scenes/paper.yaml", "-o", out.string()});
  EXPECT_EQ(result.exitCode, 0) << result.err;
  EXPECT_TRUE(nlohmann::json::parse(readFile(out / "statics.json"))["statics"]["problem"].is_null());
}

// Utilisation is tension over breaking strength, which a run checks on synthetic rope only; a
// line of wire or chain has none to report, and saying 0.000 would read as "unloaded".
TEST(RunSummary, UtilisationOnlyWhereASegmentHasABreakingStrength) {
  const fs::path out = test::freshTestDirectory();
  const auto wire = runProcess({buoysimExecutable(), "simulate", "scenes/fairlead_airy.yaml", "-o",
                                (out / "wire").string(), "--duration", "1"});
  EXPECT_EQ(wire.exitCode, 0) << wire.err;
  EXPECT_NE(wire.out.find("max utilisation T/B_s: none (no synthetic segment: a run checks only synthetic rope "
                          "against its breaking strength)"),
            std::string::npos)
      << wire.out;
  const auto rope = runProcess({buoysimExecutable(), "simulate", "scenes/paper.yaml", "-o", (out / "rope").string(),
                                "--duration", "1"});
  EXPECT_EQ(rope.exitCode, 0) << rope.err;
  EXPECT_TRUE(std::regex_search(rope.out, std::regex("max utilisation T/B_s = 0\\.0[0-9]{2}\\n"))) << rope.out;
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
