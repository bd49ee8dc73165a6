// `buoysim run --layout report` as a user meets it: the real binary writes an MP4 of the
// requested size whose frames hold the 3-D view and the panels, and says so, with the
// simulation's speed and the video's on lines of their own.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "mp4_probe.hpp"
#include "process_runner.hpp"

namespace buoysim {
namespace {

TEST(ReportVideo, RunWritesAnMp4OfTheRequestedSizeWithTheLayout) {
  const std::filesystem::path dir = test::freshTestDirectory();
  const test::ProcessResult result = test::runProcess(
      {test::buoysimExecutable(), "run", "scenes/paper.yaml", "-o", dir.string(), "--duration", "20", "--layout",
       "report", "--video-start", "10", "--video-duration", "1", "--fps", "6", "--width", "640", "--height", "360",
       "--set", "line.elements=12", "--set", "simulation.analysis_start_s=0"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.out.find("rendered 6 frames (640x360, report layout: 3-D view 384x360 + panels"), std::string::npos)
      << result.out;
  // The simulation's own speed and the video's each on a line of its own.
  const std::regex simulation(R"(\n  simulation: [0-9.]+ s wall, [0-9]+x real time\n)");
  const std::regex video(R"(\n  drawing and encoding: [0-9.]+ s, [0-9.]+ frames/s\n)");
  EXPECT_TRUE(std::regex_search(result.out, simulation)) << result.out;
  EXPECT_TRUE(std::regex_search(result.out, video)) << result.out;
  const std::regex run(R"(\nrun 'paper': completed at t = 20.00 s, [0-9]+ steps \([0-9]+ rejected, bdf2\)\n)");
  EXPECT_TRUE(std::regex_search(result.out, run))
      << result.out;
  test::expectOurMp4(test::probeMp4(dir / "paper.mp4"), {640, 360, 6, 6.0});
  EXPECT_TRUE(std::filesystem::exists(dir / "timeseries.csv"));  // `run` still writes what simulate writes
}

TEST(ReportVideo, UnknownLayoutIsBadInputWithASuggestion) {
  const std::filesystem::path dir = test::freshTestDirectory();
  const test::ProcessResult result = test::runProcess(
      {test::buoysimExecutable(), "render", "scenes/paper.yaml", "-o", dir.string(), "--layout", "reports"});
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("video.layout: expected one of plain, report, found 'reports' (did you mean 'report'?)"),
            std::string::npos)
      << result.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "paper.mp4"));
}

}  // namespace
}  // namespace buoysim
