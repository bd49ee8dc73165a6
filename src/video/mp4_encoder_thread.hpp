// An Mp4Encoder on a thread of its own: write() hands over a copy of the frame and returns,
// so that the caller draws frame k + 1 while frame k is converted to YUV and compressed on
// the other core (x264 itself runs on one thread, Mp4Settings::threads; PLATFORM.md). The
// thread makes the same calls on the same pictures in the same order as the caller's thread
// would: the file is byte for byte the one Mp4Encoder writes alone.
// Failure and clean-up are Mp4Encoder's: an error on the thread (a full disk, a frame of
// the wrong size) is thrown again by the next write() or by finish(); without a successful
// finish() nothing appears under the target name and the temporary file is removed.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

#include "video/mp4_encoder.hpp"
#include "video/rgba_image.hpp"

namespace buoysim {

class Mp4EncoderThread {
 public:
  // Opens the file as Mp4Encoder does (and throws as it does), then starts the thread. At
  // most maxQueued frames wait for it; write() blocks beyond that, so that memory stays
  // bounded when the encoder is the slower side.
  Mp4EncoderThread(std::filesystem::path target, const Mp4Settings& settings, std::size_t maxQueued = 2);
  // Without finish(): stops the thread, drops the frames still queued and removes the
  // temporary file (the run failed elsewhere).
  ~Mp4EncoderThread();
  Mp4EncoderThread(const Mp4EncoderThread&) = delete;
  Mp4EncoderThread& operator=(const Mp4EncoderThread&) = delete;

  // Queues a copy of the picture as the next frame; throws the thread's error, if it met one.
  void write(const RgbaImage& image);
  // Encodes the frames still queued, then drains, writes the trailer and renames
  // (Mp4Encoder::finish); throws the thread's error or finish's. Idempotent.
  void finish();
  const std::filesystem::path& target() const { return encoder_.target(); }

 private:
  void work();
  // Stops the thread after the frame in hand and joins it (queued frames are dropped when
  // dropQueued, encoded otherwise).
  void stop(bool dropQueued);
  void throwIfFailed();

  Mp4Encoder encoder_;  // only the thread touches it between the constructor and stop()
  std::size_t maxQueued_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<RgbaImage> queue_;
  std::vector<RgbaImage> spare_;  // pictures the thread is done with, reused to spare allocations
  bool stopping_ = false;
  bool dropQueued_ = false;
  bool finished_ = false;
  std::exception_ptr error_;
  std::thread worker_;
};

}  // namespace buoysim
