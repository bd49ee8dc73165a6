#include "video/png_sequence_writer.hpp"

#include <fmt/core.h>

#include "io/atomic_file.hpp"
#include <stb_image_write.h>

#include <algorithm>
#include <stdexcept>
#include <system_error>

namespace buoysim {

namespace {

// RGB without the (always opaque) alpha: a quarter less data to filter and deflate.
std::vector<std::uint8_t> toRgb(const RgbaImage& image) {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(image.width) * image.height * 3);
  const std::uint8_t* in = image.pixels.data();
  for (std::size_t i = 0, o = 0; o < rgb.size(); i += 4, o += 3) {
    rgb[o] = in[i];
    rgb[o + 1] = in[i + 1];
    rgb[o + 2] = in[i + 2];
  }
  return rgb;
}

}  // namespace

PngSequenceWriter::PngSequenceWriter(std::filesystem::path directory, int threads, std::size_t maxQueued)
    : directory_(std::move(directory)), maxQueued_(std::max<std::size_t>(1, maxQueued)) {
  std::error_code error;
  std::filesystem::create_directories(directory_, error);
  if (error) throw std::runtime_error(fmt::format("cannot create '{}': {}", directory_.string(), error.message()));
  // stb tries all five PNG row filters per row by default; the "sub" filter alone halves
  // the time on rendered frames and gives the smallest files of the five (measured, 720p).
  // Set before the workers start, and the same for every writer, so there is no race.
  stbi_write_force_png_filter = 1;
  for (int i = 0; i < std::max(1, threads); ++i) workers_.emplace_back([this] { work(); });
}

PngSequenceWriter::~PngSequenceWriter() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (auto& worker : workers_) worker.join();
}

std::string PngSequenceWriter::fileName(int frameNumber) { return fmt::format("frame_{:06d}.png", frameNumber); }

void PngSequenceWriter::throwIfFailed() {
  if (!error_.empty()) throw std::runtime_error(error_);
}

void PngSequenceWriter::write(const RgbaImage& image) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return queue_.size() < maxQueued_ || !error_.empty(); });
  throwIfFailed();
  queue_.push_back({nextNumber_++, image});
  lock.unlock();
  changed_.notify_all();
}

void PngSequenceWriter::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return (queue_.empty() && busy_ == 0) || !error_.empty(); });
  throwIfFailed();
}

void PngSequenceWriter::work() {
  for (;;) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return !queue_.empty() || stopping_; });
    if (queue_.empty()) return;  // stopping, and nothing left to write
    Job job = std::move(queue_.front());
    queue_.pop_front();
    ++busy_;
    lock.unlock();
    changed_.notify_all();

    const auto target = directory_ / fileName(job.number);
    const std::vector<std::uint8_t> rgb = toRgb(job.image);
    std::string failure;
    // Encoded in memory and written by AtomicFile: stbi_write_png ignores fwrite's result,
    // so a full disk would let a truncated PNG through under its final name.
    std::string png;
    const auto append = [](void* context, void* data, int size) {
      static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
    };
    if (stbi_write_png_to_func(append, &png, job.image.width, job.image.height, 3, rgb.data(), job.image.width * 3) ==
        0) {
      failure = fmt::format("cannot encode PNG '{}'", target.string());
    } else {
      try {
        writeFileAtomically(target, png);
      } catch (const std::exception& error) {
        failure = error.what();
      }
    }

    lock.lock();
    --busy_;
    if (!failure.empty() && error_.empty()) error_ = failure;
    lock.unlock();
    changed_.notify_all();
  }
}

}  // namespace buoysim
