#include "video/mp4_encoder_thread.hpp"

#include <pthread.h>

#include <algorithm>
#include <csignal>
#include <stdexcept>
#include <utility>

namespace buoysim {

namespace {

// Ctrl-C and SIGTERM are for the threads that poll for them (the app's interrupt flag): a
// handler run on this thread could break off one of its file writes (EINTR), and the
// interrupted video would then fail instead of closing shorter.
void blockInterruptSignals() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
}

}  // namespace

Mp4EncoderThread::Mp4EncoderThread(std::filesystem::path target, const Mp4Settings& settings, std::size_t maxQueued)
    : encoder_(std::move(target), settings), maxQueued_(std::max<std::size_t>(maxQueued, 1)), worker_([this] { work(); }) {}

Mp4EncoderThread::~Mp4EncoderThread() { stop(true); }

void Mp4EncoderThread::write(const RgbaImage& image) {
  std::unique_lock lock(mutex_);
  if (finished_) throw std::runtime_error("MP4 encoder: write after finish");
  changed_.wait(lock, [this] { return error_ || queue_.size() < maxQueued_; });
  throwIfFailed();
  RgbaImage copy;
  if (!spare_.empty()) {
    copy = std::move(spare_.back());
    spare_.pop_back();
  }
  lock.unlock();
  copy.width = image.width;
  copy.height = image.height;
  copy.pixels.assign(image.pixels.begin(), image.pixels.end());
  lock.lock();
  queue_.push_back(std::move(copy));
  changed_.notify_all();
}

void Mp4EncoderThread::finish() {
  {
    const std::lock_guard lock(mutex_);
    if (finished_) return;
    finished_ = true;
  }
  stop(false);
  throwIfFailed();  // the thread has ended: nothing else touches error_ or the encoder
  encoder_.finish();
}

void Mp4EncoderThread::work() {
  blockInterruptSignals();
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (queue_.empty() || dropQueued_) return;  // stopped
    RgbaImage image = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    try {
      encoder_.write(image);
    } catch (...) {
      lock.lock();
      error_ = std::current_exception();
      queue_.clear();
      changed_.notify_all();
      return;
    }
    lock.lock();
    spare_.push_back(std::move(image));
    changed_.notify_all();
  }
}

void Mp4EncoderThread::stop(bool dropQueued) {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
    dropQueued_ = dropQueued;
    if (dropQueued) queue_.clear();
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void Mp4EncoderThread::throwIfFailed() {
  if (error_) std::rethrow_exception(error_);
}

}  // namespace buoysim
