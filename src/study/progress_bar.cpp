#include "study/progress_bar.hpp"

#include <algorithm>
#include <cstdio>
#include <fmt/core.h>
#include <unistd.h>

namespace buoysim::study {

ProgressBar::ProgressBar(std::string label, double total, std::string rateUnit)
    : label_(std::move(label)),
      total_(total),
      rateUnit_(std::move(rateUnit)),
      enabled_(!label_.empty() && ::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      lastDraw_(start_) {}

ProgressBar::~ProgressBar() {
  if (enabled_ && !finished_) fmt::print(stderr, "\n");
}

void ProgressBar::update(double done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - lastDraw_ < std::chrono::milliseconds(100)) return;
  lastDraw_ = now;
  draw(done);
}

void ProgressBar::finish() {
  if (!enabled_ || finished_) return;
  draw(total_);
  fmt::print(stderr, "\n");
  finished_ = true;
}

void ProgressBar::draw(double done) {
  constexpr int kWidth = 30;
  const double fraction = total_ > 0.0 ? std::clamp(done / total_, 0.0, 1.0) : 1.0;
  const int filled = static_cast<int>(fraction * kWidth);
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed_s > 0.0 ? done / elapsed_s : 0.0;
  const double eta_s = rate > 0.0 ? (total_ - done) / rate : 0.0;
  fmt::print(stderr, "\r{} [{}{}] {:5.1f}%  {:.1f} {}  ETA {:.0f} s   ", label_, std::string(filled, '#'),
             std::string(kWidth - filled, '.'), 100.0 * fraction, rate, rateUnit_, eta_s);
  std::fflush(stderr);
}

}  // namespace buoysim::study
