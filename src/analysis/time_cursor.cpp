#include "analysis/time_cursor.hpp"

#include <memory>
#include <utility>

#include "analysis/time_window.hpp"

namespace buoysim {

TimeCursor::TimeCursor(std::vector<double> times_s) : times_s_(std::move(times_s)) {}

bool TimeCursor::take(double time_s) {
  while (next_ < times_s_.size() && times_s_[next_] < time_s - kTimeTolerance_s) ++next_;
  if (next_ >= times_s_.size() || !sameTime(times_s_[next_], time_s)) return false;
  ++next_;
  return true;
}

std::vector<double> mergedFrameTimes(std::span<const double> grid_s, std::span<const double> extra_s) {
  std::vector<double> times_s;
  times_s.reserve(grid_s.size() + extra_s.size());
  std::size_t g = 0;
  for (const double extra : extra_s) {
    while (g < grid_s.size() && grid_s[g] < extra - kTimeTolerance_s) times_s.push_back(grid_s[g++]);
    if (g < grid_s.size() && sameTime(grid_s[g], extra)) continue;  // the grid's time stands for it
    if (times_s.empty() || times_s.back() != extra) times_s.push_back(extra);
  }
  times_s.insert(times_s.end(), grid_s.begin() + static_cast<std::ptrdiff_t>(g), grid_s.end());
  return times_s;
}

FrameSink atTimes(std::vector<double> times_s, FrameSink sink) {
  auto cursor = std::make_shared<TimeCursor>(std::move(times_s));
  return [cursor, sink = std::move(sink)](const Frame& frame) { return !cursor->take(frame.time_s) || sink(frame); };
}

}  // namespace buoysim
