// The frame loop: both outputs at once, and a stop request that still leaves a valid,
// shorter MP4. (A scene's frame times and outputs: tests/render/test_render_settings.cpp.)
#include <gtest/gtest.h>

#include <filesystem>

#include "mp4_probe.hpp"
#include "render/frame_renderer.hpp"
#include "render/video_recorder.hpp"
#include "render_fixtures.hpp"

namespace buoysim {
namespace {

class VideoRecorderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // One directory per test: ctest may run them in parallel.
    directory = std::filesystem::temp_directory_path() /
                (std::string("buoysim_test_recorder_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(directory);
  }
  Model model{test::paperModelDef()};
  std::filesystem::path directory;
};

TEST_F(VideoRecorderTest, StopRequestEndsAfterTheCurrentFrameWithAValidMp4) {
  const Frame reference = test::syntheticFrame(model, 0.0);
  FrameRenderer renderer(model, test::testPicture(320, 180, 0), "test", reference);
  RecorderOutputs outputs;
  outputs.mp4 = directory / "stopped.mp4";
  outputs.mp4Settings.fps = test::kTestFps;
  outputs.mp4Settings.preset = "ultrafast";
  int written = 0;
  bool stop = false;
  VideoRecorder recorder(renderer, outputs, [&] { return stop; }, [&](int frames) { written = frames; });
  int delivered = 0;
  for (int k = 0; k < 50; ++k) {
    if (k == 6) stop = true;  // as if SIGINT arrived while frame 7 was being drawn
    ++delivered;
    if (!recorder.addFrame(test::syntheticFrame(model, 100.0 + k / test::kTestFps))) break;
  }
  const RecordingSummary summary = recorder.finish();
  EXPECT_EQ(delivered, 7);
  EXPECT_EQ(summary.frames, 7);
  EXPECT_EQ(written, 7);
  EXPECT_TRUE(summary.interrupted);
  const test::Mp4Facts facts = test::probeMp4(outputs.mp4);
  EXPECT_EQ(facts.decodedFrames, 7);
  EXPECT_NEAR(facts.streamDuration_s, 7 / test::kTestFps, 1e-6);
  EXPECT_EQ(facts.width, 320);
  EXPECT_GT(facts.firstFrameMeanLuma, 30.0) << "the picture is not black";
}

TEST_F(VideoRecorderTest, WritesMp4AndPngSequenceTogether) {
  RecorderOutputs outputs;
  outputs.mp4 = directory / "both.mp4";
  outputs.pngDirectory = directory / "frames";
  outputs.mp4Settings.fps = test::kTestFps;
  outputs.mp4Settings.preset = "ultrafast";
  const Frame reference = test::syntheticFrame(model, 0.0);
  FrameRenderer renderer(model, test::testPicture(160, 90, 0), "both", reference);
  VideoRecorder recorder(renderer, outputs);
  for (int k = 0; k < 4; ++k) recorder.addFrame(test::syntheticFrame(model, k / test::kTestFps));
  EXPECT_EQ(recorder.finish().frames, 4);
  EXPECT_EQ(test::probeMp4(outputs.mp4).decodedFrames, 4);
  EXPECT_TRUE(std::filesystem::exists(outputs.pngDirectory / "frame_000004.png"));
}

}  // namespace
}  // namespace buoysim
