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

}  // namespace buoysim::test
