// `buoysim run --duration` shorter than the scene's video start: the video window moves to
// the end of the shortened run (its last video.duration_s seconds, or all of it), with a
// note on stderr and an entry in summary.json. A start given on the command line is kept,
// and a window that then holds no frame stays an error.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../render/mp4_probe.hpp"
#include "process_runner.hpp"

namespace buoysim::app {
namespace {

namespace fs = std::filesystem;

// scenes/paper.yaml: video.start_s 120 (line 63, column 12), 60 s long; a tiny picture.
std::vector<std::string> runPaper(const fs::path& outputDir, std::vector<std::string> extra) {
  std::vector<std::string> arguments{test::buoysimExecutable(), "run", "scenes/paper.yaml", "-o", outputDir.string(),
                                     "--duration", "2", "--fps", "5", "--width", "64", "--height", "64", "--msaa", "0"};
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  return arguments;
}

TEST(ShortenedVideo, WindowPastTheEndShowsTheRunsLastSeconds) {
  const fs::path out = test::freshTestDirectory() / "run";
  const auto result = test::runProcess(runPaper(out, {"--video-duration", "1"}));
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const std::string reason = "--duration 2 s ends the run before video.start_s = 120 s (scenes/paper.yaml:63:12): "
                             "the video shows the run's last 1 s, from 1 s, instead";
  EXPECT_NE(result.err.find("buoysim: note: " + reason + "\n"), std::string::npos) << result.err;
  const nlohmann::json summary = nlohmann::json::parse(test::readFile(out / "summary.json"));
  EXPECT_EQ(summary["video_start_adjusted"], (nlohmann::json{{"from_s", 120.0}, {"to_s", 1.0}, {"reason", reason}}));
  EXPECT_EQ(summary["analysis_start_adjusted"]["to_s"], 0.0);
  EXPECT_EQ(test::probeMp4(out / "paper.mp4").decodedFrames, 5) << "t = 1.0 ... 1.8 s at 5 fps";
}

TEST(ShortenedVideo, WindowLongerThanTheRunShowsAllOfIt) {
  const fs::path out = test::freshTestDirectory() / "run";
  const auto result = test::runProcess(runPaper(out, {}));
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.err.find("buoysim: note: --duration 2 s ends the run before video.start_s = 120 s "
                            "(scenes/paper.yaml:63:12): the video starts at 0 s instead (its 60 s do not fit the run)\n"),
            std::string::npos)
      << result.err;
  EXPECT_EQ(test::probeMp4(out / "paper.mp4").decodedFrames, 10);
}

TEST(ShortenedVideo, AStartFromTheCommandLineStaysAnError) {
  const fs::path out = test::freshTestDirectory() / "run";
  const auto result = test::runProcess(runPaper(out, {"--video-start", "50"}));
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("buoysim: error: the video window (start 50 s, duration 60 s) holds no frame of the 2 s run"),
            std::string::npos)
      << result.err;
  EXPECT_EQ(result.err.find("video.start_s = "), std::string::npos) << "no note: the start was not moved";
}

}  // namespace
}  // namespace buoysim::app
