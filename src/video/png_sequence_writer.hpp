// A numbered PNG sequence (frame_000001.png, ...) written by a pool of worker threads:
// stb_image_write's PNG encoder is slow (100-300 ms per 720p frame, PLATFORM.md), so
// frames are compressed in parallel while the renderer goes on. Each file appears under
// its final name only when complete.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "video/rgba_image.hpp"

namespace buoysim {

class PngSequenceWriter {
 public:
  // Creates `directory` if needed. At most maxQueued frames wait in memory; write() blocks
  // beyond that, so a slow disk or encoder cannot exhaust memory.
  explicit PngSequenceWriter(std::filesystem::path directory, int threads = 2, std::size_t maxQueued = 6);
  ~PngSequenceWriter();  // waits for the queued frames
  PngSequenceWriter(const PngSequenceWriter&) = delete;
  PngSequenceWriter& operator=(const PngSequenceWriter&) = delete;

  // Queues a copy of the picture as the next frame; throws std::runtime_error if an earlier
  // frame could not be written.
  void write(const RgbaImage& image);
  // Waits until every queued frame is on disk; throws the first write error.
  void finish();

  static std::string fileName(int frameNumber);  // frame_000001.png for 1
  int framesQueued() const { return nextNumber_ - 1; }

 private:
  struct Job {
    int number;
    RgbaImage image;
  };
  void work();
  void throwIfFailed();

  std::filesystem::path directory_;
  std::size_t maxQueued_;
  int nextNumber_ = 1;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  int busy_ = 0;
  bool stopping_ = false;
  std::string error_;
  std::vector<std::thread> workers_;
};

}  // namespace buoysim
