// An MP4 of N frames read back with libavformat/libavcodec: N frames, N / fps seconds, the
// right size, H.264 yuv420p tagged BT.709, moov first; invalid sizes are refused. The encoder
// on its own thread (Mp4EncoderThread) writes the same bytes as on the caller's, and fails
// and cleans up as it does.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "file_size_limit.hpp"
#include "mp4_probe.hpp"
#include "video/mp4_encoder.hpp"
#include "video/mp4_encoder_thread.hpp"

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
template <class Encoder>
void expectDestroyedWithoutFinishLeavesNoFile(const std::string& name) {
  const auto path = scratch(name);
  {
    Encoder encoder(path, {160, 90, 10.0, 23, "ultrafast", 1});
    for (int i = 0; i < 7; ++i) encoder.write(testImage(160, 90, i));
    EXPECT_EQ(temporariesOf(path).size(), 1u) << "the frames go to a temporary file";
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_TRUE(temporariesOf(path).empty());
}

TEST(Mp4Encoder, DestroyedWithoutFinishLeavesNoFile) {
  expectDestroyedWithoutFinishLeavesNoFile<Mp4Encoder>("unfinished.mp4");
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

std::string bytesOf(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

// The frames go to the encoder in the order written, through the same calls: the files are
// the same bytes, with the thread ahead by one frame or by several.
TEST(Mp4EncoderThread, WritesTheBytesOfTheEncoderOnTheCallersThread) {
  constexpr int kFrames = 45, kWidth = 320, kHeight = 180;
  const Mp4Settings settings{kWidth, kHeight, 30.0, 20, "veryfast", 1};
  const auto serialPath = scratch("serial.mp4");
  Mp4Encoder serial(serialPath, settings);
  for (int i = 0; i < kFrames; ++i) serial.write(testImage(kWidth, kHeight, i));
  serial.finish();
  const std::string expected = bytesOf(serialPath);
  ASSERT_GT(expected.size(), 1000u);
  for (const std::size_t maxQueued : {std::size_t{1}, std::size_t{2}, std::size_t{8}}) {
    const auto path = scratch("threaded.mp4");
    Mp4EncoderThread threaded(path, settings, maxQueued);
    for (int i = 0; i < kFrames; ++i) threaded.write(testImage(kWidth, kHeight, i));
    EXPECT_FALSE(std::filesystem::exists(path)) << "the final name appears only when complete";
    threaded.finish();
    EXPECT_TRUE(bytesOf(path) == expected) << "with " << maxQueued << " frames queued";
    EXPECT_TRUE(temporariesOf(path).empty());
  }
}

// Stopped with frames still queued: they are dropped with the temporary file.
TEST(Mp4EncoderThread, DestroyedWithoutFinishLeavesNoFile) {
  expectDestroyedWithoutFinishLeavesNoFile<Mp4EncoderThread>("threaded_unfinished.mp4");
}

// Noise, which lossless H.264 cannot shrink much: the first frames fill the muxer's buffer,
// so that the file is written (and the disk found full) while frames are still coming.
RgbaImage noiseImage(int width, int height, int index) {
  RgbaImage image(width, height);
  std::uint32_t state = 2654435761u * static_cast<std::uint32_t>(index + 1);
  for (std::uint8_t& byte : image.pixels) {
    state = state * 1664525u + 1013904223u;  // Numerical Recipes' LCG
    byte = static_cast<std::uint8_t>(state >> 24);
  }
  return image;
}

// The thread's error (a write of the muxer's buffer while the frames come) comes back to the
// caller from a later write, with its message, and the temporary file goes.
TEST(Mp4EncoderThread, FullDiskIsAnErrorAndLeavesNoFile) {
  const auto path = scratch("threaded_full.mp4");
  const std::string outcome = test::outcomeUnderFileSizeLimit(4096, "File too large", [&] {
    Mp4EncoderThread encoder(path, {320, 180, 10.0, 0, "ultrafast", 1});
    for (int i = 0; i < 30; ++i) encoder.write(noiseImage(320, 180, i));
    throw std::runtime_error("every frame was taken: the disk was not found full");
  });
  EXPECT_EQ(outcome, "the expected error");
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_TRUE(temporariesOf(path).empty()) << "the failed encoder left its temporary file";
}

// A frame the thread finds wrong is an error of the next write, or of finish when no write
// follows (finish encodes every frame handed over first).
TEST(Mp4EncoderThread, WrongFrameIsAnErrorOfALaterCall) {
  const auto path = scratch("threaded_mismatch.mp4");
  {
    Mp4EncoderThread encoder(path, {320, 180, 25.0, 23, "ultrafast", 1});
    encoder.write(testImage(320, 180, 0));
    encoder.write(testImage(160, 90, 1));
    EXPECT_THROW(encoder.finish(), std::runtime_error);
  }
  {
    Mp4EncoderThread encoder(path, {320, 180, 25.0, 23, "ultrafast", 1});
    encoder.write(testImage(160, 90, 0));
    const auto writeOnThenFinish = [&] {
      for (int i = 1; i < 10; ++i) encoder.write(testImage(320, 180, i));
      encoder.finish();
    };
    EXPECT_THROW(writeOnThenFinish(), std::runtime_error);
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_TRUE(temporariesOf(path).empty());
}

}  // namespace
}  // namespace buoysim
