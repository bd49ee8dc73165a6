// An H.264 MP4 written with FFmpeg (libx264): yuv420p, BT.709 colour tagged in the stream
// and converted accordingly, moov atom up front (faststart). The file is written under a
// temporary name and renamed when finish() has drained the encoder and written the
// trailer, so a file under the final name is always playable. Only finish() commits: an
// encoder that fails, or is destroyed without finish() (the run failed elsewhere), removes
// its temporary file and leaves nothing under the final name.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "video/rgba_image.hpp"

namespace buoysim {

struct Mp4Settings {
  int width = 1280;   // must be even (yuv420p)
  int height = 720;
  double fps = 30.0;  // any positive rate; stored as a rational
  int crf = 20;       // x264 constant rate factor, 0 (lossless) .. 51
  std::string preset = "veryfast";
  int threads = 1;    // x264 threads; the renderer already keeps the cores busy (PLATFORM.md)
};

class Mp4Encoder {
 public:
  Mp4Encoder(std::filesystem::path target, const Mp4Settings& settings);  // throws std::runtime_error
  // Without finish(), discards the frames and removes the temporary file: a run that
  // failed (a full disk, a CSV that could not be written) must not leave a video that looks
  // like its result. An interrupted run calls finish() and keeps a shorter, valid MP4.
  ~Mp4Encoder();
  Mp4Encoder(const Mp4Encoder&) = delete;
  Mp4Encoder& operator=(const Mp4Encoder&) = delete;

  void write(const RgbaImage& image);  // the next frame; its size must match the settings
  // Drain, trailer, close, rename; idempotent. On failure the temporary file is removed.
  void finish();
  const std::filesystem::path& target() const { return target_; }

 private:
  struct Impl;
  std::filesystem::path target_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace buoysim
