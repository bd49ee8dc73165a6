// `--duration` shorter than the scene's analysis start: a quick look on the command line
// runs, with the statistics from the end of the wave ramp (or from 0), a note on stderr and
// an entry in summary.json. A start given on the command line, or a duration given like
// the file's (--set), keeps the inconsistency an error.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "process_runner.hpp"

namespace buoysim::app {
namespace {

namespace fs = std::filesystem;
using test::buoysimExecutable;
using test::readFile;
using test::runProcess;

// scenes/paper.yaml: analysis_start_s 100 at line 53, column 21; a 20 s wave ramp.
constexpr const char* kFileStart = "simulation.analysis_start_s = 100 s (scenes/paper.yaml:53:21)";

std::vector<std::string> simulatePaper(const fs::path& outputDir, std::vector<std::string> extra) {
  std::vector<std::string> arguments{buoysimExecutable(), "simulate", "scenes/paper.yaml", "-o", outputDir.string()};
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  return arguments;
}

nlohmann::json summaryOf(const fs::path& dir) { return nlohmann::json::parse(readFile(dir / "summary.json")); }

TEST(DurationOption, ShorterThanTheRampStartsTheStatisticsAtZero) {
  const fs::path out = test::freshTestDirectory() / "run";
  const auto result = runProcess(simulatePaper(out, {"--duration", "2"}));
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const std::string reason = std::string("--duration 2 s ends the run before ") + kFileStart +
                             ": the statistics start at 0 s instead (the wave ramp of 20 s lasts the whole run)";
  EXPECT_NE(result.err.find("buoysim: note: " + reason + "\n"), std::string::npos) << result.err;
  const nlohmann::json summary = summaryOf(out);
  EXPECT_EQ(summary["analysis_window_s"], nlohmann::json::array({0.0, 2.0}));
  EXPECT_EQ(summary["analysis_start_adjusted"], (nlohmann::json{{"from_s", 100.0}, {"to_s", 0.0}, {"reason", reason}}));
  EXPECT_EQ(summary["parameters"]["simulation"]["analysis_start_s"], 0.0) << "the parameters say what ran";
  EXPECT_EQ(summary["top_tension"]["samples"], 21);
}

TEST(DurationOption, LongerThanTheRampStartsTheStatisticsAtItsEnd) {
  const fs::path out = test::freshTestDirectory() / "run";
  const auto result = runProcess(simulatePaper(out, {"--duration", "30"}));
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.err.find(std::string("buoysim: note: --duration 30 s ends the run before ") + kFileStart +
                            ": the statistics start at the end of the wave ramp, 20 s, instead\n"),
            std::string::npos)
      << result.err;
  const nlohmann::json summary = summaryOf(out);
  EXPECT_EQ(summary["analysis_window_s"], nlohmann::json::array({20.0, 30.0}));
  EXPECT_EQ(summary["analysis_start_adjusted"]["to_s"], 20.0);
  EXPECT_EQ(summary["top_tension"]["samples"], 101);
}

TEST(DurationOption, PastTheAnalysisStartChangesNothing) {
  const fs::path out = test::freshTestDirectory() / "run";
  const auto result = runProcess(simulatePaper(out, {"--duration", "101"}));
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(result.err.find("note:"), std::string::npos) << result.err;
  const nlohmann::json summary = summaryOf(out);
  EXPECT_EQ(summary["analysis_window_s"], nlohmann::json::array({100.0, 101.0}));
  EXPECT_FALSE(summary.contains("analysis_start_adjusted"));
}

TEST(DurationOption, AnAnalysisStartFromTheCommandLineStaysAnError) {
  const fs::path out = test::freshTestDirectory() / "run";
  const auto result = runProcess(simulatePaper(out, {"--duration", "2", "--set", "simulation.analysis_start_s=5"}));
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("--set simulation.analysis_start_s=5: error: simulation.analysis_start_s: expected 0 <= "
                            "analysis_start_s < duration_s = 2, found 5"),
            std::string::npos)
      << result.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(DurationOption, ADurationSetLikeTheFileStaysAnError) {
  const fs::path out = test::freshTestDirectory() / "run";
  const auto result = runProcess(simulatePaper(out, {"--set", "simulation.duration_s=2"}));
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("scenes/paper.yaml:53:21: error: simulation.analysis_start_s: expected 0 <= "
                            "analysis_start_s < duration_s = 2, found 100"),
            std::string::npos)
      << result.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace buoysim::app
