// The PNG sequence: numbered files, complete and pixel-exact, written by worker threads.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "file_size_limit.hpp"
#include "video/png_sequence_writer.hpp"

namespace buoysim {
namespace {

TEST(PngSequence, NumberedFilesHoldTheExactPixels) {
  const auto directory = std::filesystem::temp_directory_path() / "buoysim_test_png";
  std::filesystem::remove_all(directory);
  constexpr int kFrames = 5, kWidth = 64, kHeight = 48;
  {
    PngSequenceWriter writer(directory, 2, 2);
    for (int i = 0; i < kFrames; ++i) {
      RgbaImage image(kWidth, kHeight);
      for (std::size_t p = 0; p < image.pixels.size(); p += 4) {
        image.pixels[p] = static_cast<std::uint8_t>(i * 40);
        image.pixels[p + 1] = static_cast<std::uint8_t>(p % 251);
        image.pixels[p + 2] = 7;
        image.pixels[p + 3] = 255;
      }
      writer.write(image);
    }
    writer.finish();
  }
  EXPECT_EQ(PngSequenceWriter::fileName(1), "frame_000001.png");
  for (int i = 0; i < kFrames; ++i) {
    const auto file = directory / PngSequenceWriter::fileName(i + 1);
    int width = 0, height = 0, channels = 0;
    unsigned char* pixels = stbi_load(file.c_str(), &width, &height, &channels, 3);
    ASSERT_NE(pixels, nullptr) << file;
    EXPECT_EQ(width, kWidth);
    EXPECT_EQ(height, kHeight);
    EXPECT_EQ(pixels[0], i * 40);
    EXPECT_EQ(pixels[3 * 10 + 1], (4 * 10) % 251);
    EXPECT_EQ(pixels[2], 7);
    stbi_image_free(pixels);
  }
  EXPECT_FALSE(std::filesystem::exists(directory / PngSequenceWriter::fileName(kFrames + 1)));
  EXPECT_TRUE(std::filesystem::is_empty(directory) == false);
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    EXPECT_EQ(entry.path().extension(), ".png") << "no temporary file is left behind";
  }
}

// stbi_write_png ignored a failed write: a full disk left a truncated frame under its name.
TEST(PngSequence, FullDiskIsAnErrorAndLeavesNoTruncatedFrame) {
  const auto directory = std::filesystem::temp_directory_path() / "buoysim_test_png_full";
  std::filesystem::remove_all(directory);
  const std::string expected = "frame_000001.png': File too large";
  const std::string outcome = test::outcomeUnderFileSizeLimit(1024, expected, [&] {
    PngSequenceWriter writer(directory, 1);
    RgbaImage image(64, 48);
    std::uint32_t noise = 2463534242u;  // xorshift32: a picture that deflates badly, ~9 kB of PNG
    for (std::uint8_t& value : image.pixels) {
      noise ^= noise << 13;
      noise ^= noise >> 17;
      noise ^= noise << 5;
      value = static_cast<std::uint8_t>(noise >> 24);
    }
    writer.write(image);
    writer.finish();
  });
  EXPECT_EQ(outcome, "the expected error");
  EXPECT_TRUE(std::filesystem::is_empty(directory)) << "a truncated frame or its temporary file was left";
  std::filesystem::remove_all(directory);
}

TEST(PngSequence, UnwritableDirectoryIsAnError) {
  EXPECT_THROW(PngSequenceWriter("/proc/buoysim-cannot-exist", 1), std::runtime_error);
}

}  // namespace
}  // namespace buoysim
