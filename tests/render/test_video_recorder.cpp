// The frame loop: frame times, both outputs at once, and a stop request that still leaves
// a valid, shorter MP4.
#include <gtest/gtest.h>

#include <filesystem>

#include "mp4_probe.hpp"
#include "render/frame_renderer.hpp"
#include "render/video_recorder.hpp"
#include "render_fixtures.hpp"

namespace buoysim {
namespace {

TEST(VideoFrameTimes, ExactTimesInsideTheWindow) {
  VideoDef video;
  video.start_s = 120.0;
  video.duration_s = 60.0;
  video.fps = 30.0;
  const auto times = videoFrameTimes(video, 600.0);
  ASSERT_EQ(times.size(), 1800u);
  EXPECT_DOUBLE_EQ(times.front(), 120.0);
  EXPECT_NEAR(times.back(), 120.0 + 1799.0 / 30.0, 1e-12);
  EXPECT_EQ(videoFrameTimes(video, 150.0).size(), 900u) << "clipped to the simulation";
  video.duration_s = -1.0;
  EXPECT_EQ(videoFrameTimes(video, 130.0).size(), 300u) << "negative duration: to the end";
}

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
  const VideoDef video = test::testVideo(320, 180, 0);
  FrameRenderer renderer(model, video, CameraDef{}, "test", reference);
  RecorderOutputs outputs;
  outputs.mp4 = directory / "stopped.mp4";
  outputs.mp4Settings.fps = video.fps;
  outputs.mp4Settings.preset = "ultrafast";
  int written = 0;
  bool stop = false;
  VideoRecorder recorder(renderer, outputs, [&] { return stop; }, [&](int frames) { written = frames; });
  int delivered = 0;
  for (int k = 0; k < 50; ++k) {
    if (k == 6) stop = true;  // as if SIGINT arrived while frame 7 was being drawn
    ++delivered;
    if (!recorder.addFrame(test::syntheticFrame(model, 100.0 + k / video.fps))) break;
  }
  const RecordingSummary summary = recorder.finish();
  EXPECT_EQ(delivered, 7);
  EXPECT_EQ(summary.frames, 7);
  EXPECT_EQ(written, 7);
  EXPECT_TRUE(summary.interrupted);
  const test::Mp4Facts facts = test::probeMp4(outputs.mp4);
  EXPECT_EQ(facts.decodedFrames, 7);
  EXPECT_NEAR(facts.streamDuration_s, 7 / video.fps, 1e-6);
  EXPECT_EQ(facts.width, 320);
  EXPECT_GT(facts.firstFrameMeanLuma, 30.0) << "the picture is not black";
}

TEST_F(VideoRecorderTest, WritesMp4AndPngSequenceTogether) {
  SceneDef scene;
  scene.name = "both";
  scene.video = test::testVideo(160, 90, 0);
  scene.video.png = true;
  scene.video.preset = "ultrafast";
  const RecorderOutputs outputs = recorderOutputsFor(scene, directory);
  EXPECT_EQ(outputs.mp4, directory / "both.mp4");
  EXPECT_EQ(outputs.pngDirectory, directory / "frames");
  const Frame reference = test::syntheticFrame(model, 0.0);
  FrameRenderer renderer(model, scene.video, scene.camera, "both", reference);
  VideoRecorder recorder(renderer, outputs);
  for (int k = 0; k < 4; ++k) recorder.addFrame(test::syntheticFrame(model, k / scene.video.fps));
  EXPECT_EQ(recorder.finish().frames, 4);
  EXPECT_EQ(test::probeMp4(outputs.mp4).decodedFrames, 4);
  EXPECT_TRUE(std::filesystem::exists(outputs.pngDirectory / "frame_000004.png"));
}

}  // namespace
}  // namespace buoysim
