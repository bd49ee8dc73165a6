// An MP4 of N frames read back with libavformat/libavcodec: N frames, N / fps seconds, the
// right size, H.264 yuv420p tagged BT.709, moov first; invalid sizes are refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "file_size_limit.hpp"
#include "mp4_probe.hpp"
#include "video/mp4_encoder.hpp"

namespace buoysim {
namespace {

// The temporary files of one target, <target>.tmp-<pid>-<n>.
std::vector<std::filesystem::path> temporariesOf(const std::filesystem::path& target) {
  std::vector<std::filesystem::path> found;
  for (const auto& entry : std::filesystem::directory_iterator(target.parent_path()))
    if (entry.path().filename().string().rfind(target.filename().string() + ".tmp-", 0) == 0) found.push_back(entry);
  return found;
}

// The path, and any temporary file an earlier (killed) test run left for it, removed.
std::filesystem::path scratch(const std::string& name) {
  const auto directory = std::filesystem::temp_directory_path() / "buoysim_test_video";
  std::filesystem::create_directories(directory);
  const auto path = directory / name;
  std::filesystem::remove(path);
  for (const auto& temporary : temporariesOf(path)) std::filesystem::remove(temporary);
  return path;
}

// A moving gradient, so every frame differs.
RgbaImage testImage(int width, int height, int index) {
  RgbaImage image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = image.pixels.data() + (static_cast<std::size_t>(y) * width + x) * 4;
      p[0] = static_cast<std::uint8_t>((x + 4 * index) % 256);
      p[1] = static_cast<std::uint8_t>(y % 256);
      p[2] = 128;
      p[3] = 255;
    }
  }
  return image;
}

TEST(Mp4Encoder, FramesDurationAndSizeReadBack) {
  const auto path = scratch("frames.mp4");
  constexpr int kFrames = 37, kWidth = 320, kHeight = 180;
  constexpr double kFps = 25.0;
  Mp4Encoder encoder(path, {kWidth, kHeight, kFps, 23, "veryfast", 1});
  for (int i = 0; i < kFrames; ++i) encoder.write(testImage(kWidth, kHeight, i));
  EXPECT_FALSE(std::filesystem::exists(path)) << "the final name appears only when complete";
  encoder.finish();
  ASSERT_TRUE(std::filesystem::exists(path));
  for (const auto& entry : std::filesystem::directory_iterator(path.parent_path()))
    EXPECT_EQ(entry.path().filename().string().rfind("frames.mp4.", 0), std::string::npos)
        << "left behind: " << entry.path();

  test::expectOurMp4(test::probeMp4(path), {kWidth, kHeight, kFrames, kFps});
}

TEST(Mp4Encoder, NonIntegerFrameRateKeepsTheDuration) {
  const auto path = scratch("ntsc.mp4");
  Mp4Encoder encoder(path, {160, 90, 29.97, 23, "ultrafast", 1});
  for (int i = 0; i < 30; ++i) encoder.write(testImage(160, 90, i));
  encoder.finish();
  const test::Mp4Facts facts = test::probeMp4(path);
  EXPECT_EQ(facts.decodedFrames, 30);
  EXPECT_NEAR(facts.streamDuration_s, 30 / 29.97, 1e-3);
}

// Without finish() the encoder belongs to a run that failed: its video is not committed.
TEST(Mp4Encoder, DestroyedWithoutFinishLeavesNoFile) {
  const auto path = scratch("unfinished.mp4");
  {
    Mp4Encoder encoder(path, {160, 90, 10.0, 23, "ultrafast", 1});
    for (int i = 0; i < 7; ++i) encoder.write(testImage(160, 90, i));
    EXPECT_EQ(temporariesOf(path).size(), 1u) << "the frames go to a temporary file";
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_TRUE(temporariesOf(path).empty());
}

TEST(Mp4Encoder, FullDiskIsAnErrorAndLeavesNoFile) {
  const auto path = scratch("full.mp4");
  const std::string outcome = test::outcomeUnderFileSizeLimit(4096, "File too large", [&] {
    Mp4Encoder encoder(path, {320, 180, 10.0, 0, "ultrafast", 1});  // CRF 0: lossless, large frames
    for (int i = 0; i < 30; ++i) encoder.write(testImage(320, 180, i));
    encoder.finish();
  });
  EXPECT_EQ(outcome, "the expected error");
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_TRUE(temporariesOf(path).empty()) << "the failed encoder left its temporary file";
}

TEST(Mp4Encoder, OddSizeAndWrongFramesAreRefused) {
  EXPECT_THROW(Mp4Encoder(scratch("odd.mp4"), {321, 180, 25.0, 23, "veryfast", 1}), std::runtime_error);
  EXPECT_THROW(Mp4Encoder(scratch("nofps.mp4"), {320, 180, 0.0, 23, "veryfast", 1}), std::runtime_error);
  Mp4Encoder encoder(scratch("mismatch.mp4"), {320, 180, 25.0, 23, "veryfast", 1});
  EXPECT_THROW(encoder.write(testImage(160, 90, 0)), std::runtime_error);
}

TEST(Mp4Encoder, UnknownPresetIsAnError) {
  EXPECT_THROW(Mp4Encoder(scratch("preset.mp4"), {320, 180, 25.0, 23, "warp-speed", 1}), std::runtime_error);
}

}  // namespace
}  // namespace buoysim
