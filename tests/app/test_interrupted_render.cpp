// `buoysim render` and `buoysim run` stopped by SIGINT or SIGTERM part-way through their
// video, through the real binary: the MP4 under its final name must be a complete file of
// exactly the frames drawn before the stop, read back and decoded with libavformat/libavcodec;
// `run` also leaves its CSVs and a summary marked interrupted.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../render/mp4_probe.hpp"
#include "process_runner.hpp"

namespace buoysim::app {
namespace {

namespace fs = std::filesystem;

// A small, short video of the paper's scene: 1.2 s at 25 fps from t = 0 is 30 frames.
constexpr int kWidth = 320;
constexpr int kHeight = 180;
constexpr double kFps = 25.0;
constexpr int kAllFrames = 30;
constexpr const char* kInterruptedLine = "interrupted: the video stops early but is complete and playable";

std::vector<std::string> renderInto(const fs::path& outputDir) {
  return {test::buoysimExecutable(), "render", "scenes/paper.yaml", "-o", outputDir.string(),
          "--set", "line.elements=10", "--set", "simulation.duration_s=2", "--set", "simulation.analysis_start_s=0",
          "--video-start", "0", "--video-duration", "1.2", "--fps", "25",
          "--width", std::to_string(kWidth), "--height", std::to_string(kHeight), "--msaa", "0"};
}

// The folder holds paper.mp4 and nothing else (no temporary file), and the MP4 decodes to
// `frames` frames of the requested size lasting frames / fps.
void expectOnlyAnMp4Of(const fs::path& outputDir, int frames) {
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(outputDir)) names.push_back(entry.path().filename());
  EXPECT_EQ(names, std::vector<std::string>{"paper.mp4"});
  // Durations are whole ticks of the 1/25 s time base: exact up to the container's microseconds.
  test::expectOurMp4(test::probeMp4(outputDir / "paper.mp4"), {kWidth, kHeight, frames, kFps, 1e-9});
}

// The render loop polls for a stop once per frame, after writing it, and nothing else in
// `render` polls: the hook's N-th poll comes right after frame N, so exactly N frames are
// in the video.
void expectStoppedAfter(int frames, const char* signal, int exitCode) {
  ASSERT_TRUE(frames > 0 && frames <= kAllFrames) << "a stop within the video";
  const fs::path out = test::freshTestDirectory() / "render";
  test::ProcessOptions options;
  options.environment = {"BUOYSIM_TEST_RAISE_SIGNAL_AFTER_FRAMES=" + std::to_string(frames),
                         std::string("BUOYSIM_TEST_RAISE_SIGNAL=") + signal};
  const test::ProcessResult result = test::runProcess(renderInto(out), options);
  EXPECT_EQ(result.signal, 0) << "killed instead of stopping";
  EXPECT_EQ(result.exitCode, exitCode) << result.err;
  const std::string rendered = "rendered " + std::to_string(frames) + " frames (320x180";
  EXPECT_NE(result.out.find(rendered), std::string::npos) << result.out;
  EXPECT_NE(result.out.find(kInterruptedLine), std::string::npos) << result.out;
  expectOnlyAnMp4Of(out, frames);
}

TEST(InterruptedRender, SigintAfterSevenFramesLeavesAValidMp4OfSevenFramesAndExits130) {
  expectStoppedAfter(7, "INT", 130);
}

TEST(InterruptedRender, SigtermAfterTwelveFramesLeavesAValidMp4OfTwelveFramesAndExits143) {
  expectStoppedAfter(12, "TERM", 143);
}

// The signal arrives while the last frame is drawn: the video is whole, but the caller asked
// to stop and must see it in the exit code.
TEST(InterruptedRender, SigintDuringTheLastFrameKeepsTheWholeVideoAndStillExits130) {
  expectStoppedAfter(kAllFrames, "INT", 130);
}

TEST(InterruptedRender, UninterruptedRenderOfTheSameVideoHasEveryFrame) {
  const fs::path out = test::freshTestDirectory() / "render";
  const test::ProcessResult result = test::runProcess(renderInto(out));
  EXPECT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.out.find("rendered 30 frames (320x180"), std::string::npos) << result.out;
  EXPECT_EQ(result.out.find(kInterruptedLine), std::string::npos) << result.out;
  expectOnlyAnMp4Of(out, kAllFrames);
}

// `run` polls once per delivered sample: the time-series grid (every 0.1 s) merged with the
// frame times (every 0.04 s). The 10th sample is t = 0.3 s (0, 0.04, 0.08, 0.1, 0.12, 0.16,
// 0.2, 0.24, 0.28, 0.3), a grid time after the 8th frame (t = 0.28 s).
TEST(InterruptedRun, SigintKeepsTheFramesCsvsAndAnInterruptedSummary) {
  const fs::path out = test::freshTestDirectory() / "run";
  std::vector<std::string> arguments = renderInto(out);
  arguments[1] = "run";
  test::ProcessOptions options;
  options.environment = {"BUOYSIM_TEST_RAISE_SIGNAL_AFTER_FRAMES=10", "BUOYSIM_TEST_RAISE_SIGNAL=INT"};
  const test::ProcessResult result = test::runProcess(arguments, options);
  EXPECT_EQ(result.signal, 0) << "killed instead of stopping";
  EXPECT_EQ(result.exitCode, 130) << result.err;
  EXPECT_NE(result.out.find("rendered 8 frames (320x180"), std::string::npos) << result.out;
  test::expectOurMp4(test::probeMp4(out / "paper.mp4"), {kWidth, kHeight, 8, kFps, 1e-9});
  const nlohmann::json summary = nlohmann::json::parse(test::readFile(out / "summary.json"));
  EXPECT_EQ(summary["run"]["status"], "interrupted");
  EXPECT_NEAR(summary["run"]["end_time_s"].get<double>(), 0.3, 1e-12);
  EXPECT_EQ(summary["top_tension"]["samples"], 4);  // t = 0, 0.1, 0.2, 0.3
  const std::string timeseries = test::readFile(out / "timeseries.csv");
  EXPECT_EQ(std::count(timeseries.begin(), timeseries.end(), '\n'), 2 + 4);  // header, units, 4 rows
  EXPECT_FALSE(fs::exists(out / "figures")) << "no figures of an interrupted run";
}

}  // namespace
}  // namespace buoysim::app
