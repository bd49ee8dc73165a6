// `buoysim run` and `buoysim render` that fail while their video is being written, through
// the real binary: exit 1 with the file named, and nothing left in the folder — no MP4
// under its final name (it would pass for the run's result) and no temporary file.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "process_runner.hpp"

namespace buoysim::app {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> entriesOf(const fs::path& directory) {
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(directory)) names.push_back(entry.path().filename());
  return names;
}

// A small video of the paper's scene from t = 0: 2 s at 10 fps.
std::vector<std::string> videoOf(const char* command, const fs::path& outputDir, int width, int height) {
  return {test::buoysimExecutable(), command, "scenes/paper.yaml", "-o", outputDir.string(),
          "--set", "simulation.duration_s=2", "--set", "simulation.analysis_start_s=0",
          "--video-start", "0", "--fps", "10", "--width", std::to_string(width), "--height", std::to_string(height),
          "--msaa", "0"};
}

// RLIMIT_FSIZE fails writes with EFBIG as a full disk fails them with ENOSPC. The limit lets
// the small MP4 through but not nodes.csv: the video alone would be complete, and must still
// not appear, because the run it shows failed.
TEST(FailedVideo, RunWhoseCsvCannotBeWrittenCommitsNoMp4) {
  const fs::path out = test::freshTestDirectory() / "run";
  test::ProcessOptions options;
  options.fileSizeLimit_bytes = 6000;
  const test::ProcessResult result = test::runProcess(videoOf("run", out, 160, 90), options);
  EXPECT_EQ(result.exitCode, 1) << result.err;
  EXPECT_NE(result.err.find("buoysim: error: cannot write '" + (out / "nodes.csv").string() + "': File too large"),
            std::string::npos)
      << result.err;
  EXPECT_TRUE(fs::is_empty(out)) << "left: " << testing::PrintToString(entriesOf(out));
}

// Lossless frames outgrow the limit while the video is being encoded: the encoder fails,
// and the process, which survives the failure, removes its temporary MP4.
TEST(FailedVideo, RenderOnAFullDiskRemovesItsTemporaryMp4) {
  const fs::path out = test::freshTestDirectory() / "render";
  test::ProcessOptions options;
  options.fileSizeLimit_bytes = 12000;  // the whole lossless video is ~28 kB
  std::vector<std::string> arguments = videoOf("render", out, 320, 180);
  arguments.insert(arguments.end(), {"--set", "video.crf=0", "--set", "line.elements=10"});
  const test::ProcessResult result = test::runProcess(arguments, options);
  EXPECT_EQ(result.exitCode, 1) << result.err;
  EXPECT_NE(result.err.find("buoysim: error: MP4 encoder: "), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("File too large"), std::string::npos) << result.err;
  EXPECT_TRUE(fs::is_empty(out)) << "left: " << testing::PrintToString(entriesOf(out));
}

}  // namespace
}  // namespace buoysim::app
