// `buoysim assess` as a user meets it: a small assessment of the worked example's scene runs
// its conditions as ordinary runs (the same numbers as `simulate` with the condition's keys),
// writes the report and the verdicts (and the PDF), resumes after Ctrl-C from the runs it kept
// to the same report, byte for byte, gives it again from two shards merged, and refuses bad
// input at its line and column.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "process_runner.hpp"

namespace buoysim {
namespace {

namespace fs = std::filesystem;
using test::runProcess;

// Four runs of 60 s of the harbour scene on 10 elements, every check of a point buoy on a sinker.
const std::string kTiny = "tests/assessment/data/tiny.assess.yaml";

nlohmann::json readJson(const fs::path& path) { return nlohmann::json::parse(test::readFile(path)); }

TEST(AssessCommand, WritesTheReportAndOneVerdictPerCheck) {
  const fs::path dir = test::freshTestDirectory();
  const auto result = runProcess({test::buoysimExecutable(), "assess", kTiny, "-o", (dir / "out").string(),
                                  "--threads", "2"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  ASSERT_TRUE(fs::is_regular_file(dir / "out" / "report.html"));
  const nlohmann::json verdicts = readJson(dir / "out" / "assessment.json");
  ASSERT_EQ(verdicts["checks"].size(), 7u);
  EXPECT_EQ(verdicts["checks"][0]["check"], "line_safety");
  EXPECT_EQ(verdicts["checks"][6]["check"], "fatigue");
  EXPECT_EQ(verdicts["runs"], 4);
  for (const char* run : {"calm_s1", "rough_s1", "storm_s1", "storm_s2"})
    EXPECT_TRUE(fs::is_regular_file(dir / "out" / "assessment_cache" / (std::string(run) + ".json"))) << run;
  // The storm's video: one of its two seeds (the one of the larger tension), embedded.
  std::vector<fs::path> videos;
  for (const auto& entry : fs::directory_iterator(dir / "out" / "video"))
    if (entry.path().extension() == ".mp4") videos.push_back(entry.path());
  ASSERT_EQ(videos.size(), 1u);
  const std::string report = test::readFile(dir / "out" / "report.html");
  EXPECT_NE(report.find("data:video/mp4;base64,"), std::string::npos);
  // Again (--force): the runs and the video are read back, not made again; the same report.
  const auto drawn = fs::last_write_time(videos.front());
  const auto again = runProcess({test::buoysimExecutable(), "assess", kTiny, "-o", (dir / "out").string(), "--force"});
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_EQ(fs::last_write_time(videos.front()), drawn);
  EXPECT_EQ(test::readFile(dir / "out" / "report.html"), report);
  EXPECT_NE(result.out.find("assessment 'tiny':"), std::string::npos) << result.out;
}

// A condition is the scene with its keys set: `simulate` with them as --set gives the run's
// statistics bit for bit, and the assessment's own record of the run (its buoy track) the
// same watch circle as the run's summary (the sinker barely moves: within 1 mm).
TEST(AssessCommand, AConditionIsAnOrdinaryRunOfTheScene) {
  const fs::path dir = test::freshTestDirectory();
  ASSERT_EQ(runProcess({test::buoysimExecutable(), "assess", kTiny, "-o", (dir / "out").string(), "--no-video"}).exitCode,
            0);
  const auto simulate = runProcess(
      {test::buoysimExecutable(), "simulate", "scenes/harbour_entrance.yaml", "-o", (dir / "rough").string(), "--set",
       "simulation.duration_s=60", "--set", "simulation.analysis_start_s=20", "--set", "line.elements=10", "--set",
       "waves.height_m=1.5", "--set", "waves.period_s=6", "--set", "current.direction_deg=270"});
  ASSERT_EQ(simulate.exitCode, 0) << simulate.err;
  const nlohmann::json summary = readJson(dir / "rough" / "summary.json");
  const nlohmann::json run = readJson(dir / "out" / "assessment_cache" / "rough_s1.json");
  EXPECT_EQ(run["top_tension"]["max_N"].get<double>(), summary["top_tension"]["max_N"].get<double>());
  EXPECT_EQ(run["top_tension"]["mean_N"].get<double>(), summary["top_tension"]["mean_N"].get<double>());
  EXPECT_NEAR(run["buoy"]["max_offset_m"].get<double>(), summary["watch_circle"]["max_distance_m"].get<double>(), 1e-3);
}

TEST(AssessCommand, ResumesAfterAnInterruptToTheSameReport) {
  const fs::path dir = test::freshTestDirectory();
  const std::vector<std::string> whole{test::buoysimExecutable(), "assess", kTiny, "-o",
                                       (dir / "whole").string(), "--threads", "1", "--no-video"};
  ASSERT_EQ(runProcess(whole).exitCode, 0);

  const std::vector<std::string> resumed{test::buoysimExecutable(), "assess", kTiny, "-o",
                                         (dir / "resumed").string(), "--threads", "1", "--no-video"};
  test::ProcessOptions interrupt;
  interrupt.environment = {"BUOYSIM_TEST_RAISE_SIGNAL_AFTER_FRAMES=1000"};  // in the second run of 601 samples
  const auto stopped = runProcess(resumed, interrupt);
  EXPECT_EQ(stopped.exitCode, 130) << stopped.err;
  EXPECT_NE(stopped.err.find("the same command resumes"), std::string::npos) << stopped.err;
  EXPECT_FALSE(fs::exists(dir / "resumed" / "report.html"));
  std::size_t kept = 0;
  for (const auto& entry : fs::directory_iterator(dir / "resumed" / "assessment_cache"))
    kept += entry.path().extension() == ".json" ? 1 : 0;
  EXPECT_EQ(kept, 1u);

  const auto finished = runProcess(resumed);
  ASSERT_EQ(finished.exitCode, 0) << finished.err;
  EXPECT_NE(finished.err.find("1 of 4 runs read back"), std::string::npos) << finished.err;
  EXPECT_EQ(test::readFile(dir / "resumed" / "report.html"), test::readFile(dir / "whole" / "report.html"));
  EXPECT_EQ(test::readFile(dir / "resumed" / "assessment.json"), test::readFile(dir / "whole" / "assessment.json"));
}

// Two shards (as a Slurm job array or GNU parallel runs them) and their merge give the report of
// the whole assessment byte for byte; a merge that lacks a shard is refused.
TEST(AssessCommand, ShardsMergeIntoTheSameReport) {
  const fs::path dir = test::freshTestDirectory();
  const std::string exe = test::buoysimExecutable();
  ASSERT_EQ(runProcess({exe, "assess", kTiny, "-o", (dir / "whole").string(), "--threads", "2", "--no-video"}).exitCode,
            0);
  for (const char* shard : {"1/2", "2/2"}) {
    const auto result = runProcess({exe, "assess", kTiny, "-o", (dir / (std::string("shard") + shard[0])).string(),
                                    "--shard", shard, "--threads", "1"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_NE(result.out.find("2 of 4 runs"), std::string::npos) << result.out;
  }
  EXPECT_FALSE(fs::exists(dir / "shard1" / "report.html"));
  const auto partial =
      runProcess({exe, "assess", kTiny, "-o", (dir / "partial").string(), "--merge", (dir / "shard1").string()});
  EXPECT_EQ(partial.exitCode, 1);
  EXPECT_NE(partial.err.find("2 of 4 runs are in none of the merged folders"), std::string::npos) << partial.err;
  const auto merged = runProcess({exe, "assess", kTiny, "-o", (dir / "merged").string(), "--no-video", "--merge",
                                  (dir / "shard1").string(), (dir / "shard2").string()});
  ASSERT_EQ(merged.exitCode, 0) << merged.err;
  EXPECT_NE(merged.err.find("4 of 4 runs read back"), std::string::npos) << merged.err;
  EXPECT_EQ(test::readFile(dir / "merged" / "report.html"), test::readFile(dir / "whole" / "report.html"));
}

TEST(AssessCommand, PrintsThePdfWhenAsked) {
  const fs::path dir = test::freshTestDirectory();
  const auto result =
      runProcess({test::buoysimExecutable(), "assess", kTiny, "-o", (dir / "out").string(), "--pdf", "--no-video"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(test::readFile(dir / "out" / "report.pdf").substr(0, 5), "%PDF-");
}

TEST(AssessCommand, RefusesAnUnknownCheckAtItsLineAndColumn) {
  const fs::path dir = test::freshTestDirectory();
  const fs::path file = dir / "typo.assess.yaml";
  std::ofstream(file) << "name: typo\nscene: site.yaml\ndesign_life_years: 20\nconditions: [{name: a, probability: 1}]\n"
                         "checks:\n  fatigu: {}\n";
  const auto result = runProcess({test::buoysimExecutable(), "assess", file.string(), "-o", (dir / "out").string()});
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find(file.string() + ":6:3: error: unknown key 'fatigu' in checks (did you mean 'fatigue'?)"),
            std::string::npos)
      << result.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "report.html"));
}

}  // namespace
}  // namespace buoysim
