#include "console/progress_bar.hpp"

#include <algorithm>
#include <cstdio>
#include <fmt/core.h>
#include <unistd.h>

namespace buoysim::console {

ProgressBar::~ProgressBar() {
  if (shown_) fmt::print(stderr, "\n");
}

void ProgressBar::begin(const std::string& label, double total, const std::string& rateUnit) {
  if (shown_) end(false);
  label_ = label;
  total_ = total;
  rateUnit_ = rateUnit;
  shown_ = !label_.empty() && ::isatty(STDERR_FILENO) == 1;
  start_ = std::chrono::steady_clock::now();
  lastDraw_ = start_;
}

void ProgressBar::advance(double done) {
  if (!shown_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - lastDraw_ < std::chrono::milliseconds(100)) return;
  lastDraw_ = now;
  draw(done);
}

void ProgressBar::end(bool completed) {
  if (!shown_) return;
  if (completed) draw(total_);
  fmt::print(stderr, "\n");
  shown_ = false;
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

}  // namespace buoysim::console
