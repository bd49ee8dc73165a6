// Reads an MP4 back with libavformat/libavcodec: stream facts and the decoded frames.
#pragma once

#include <filesystem>
#include <string>

namespace buoysim::test {

struct Mp4Facts {
  bool opened = false;
  std::string codec;
  std::string pixelFormat;
  int width = 0;
  int height = 0;
  int decodedFrames = 0;
  double streamDuration_s = 0.0;
  double containerDuration_s = 0.0;
  bool bt709 = false;
  bool moovBeforeMdat = false;  // faststart
  double firstFrameMeanLuma = 0.0;
};

Mp4Facts probeMp4(const std::filesystem::path& file);

// What every MP4 of ours must be (gtest expectations): H.264 in yuv420p of this size,
// BT.709, faststart (the index before the data: the trailer was written), and exactly
// `frames` frames lasting frames / fps, within durationTolerance_s.
struct ExpectedMp4 {
  int width = 0;
  int height = 0;
  int frames = 0;
  double fps = 0.0;
  double durationTolerance_s = 1e-6;
};
void expectOurMp4(const Mp4Facts& facts, const ExpectedMp4& expected);

}  // namespace buoysim::test
