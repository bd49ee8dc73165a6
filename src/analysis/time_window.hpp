// Which frames a window of time holds: one rule for every statistic, recorder, figure and
// preview. Both ends are inclusive, with one tolerance, because frame times are computed in
// more than one way and agree only to rounding: the output grid is k * output_dt_s, a video's
// frames are start_s + k / fps, a window starts at analysis_start_s or one wave period before
// the end (120 + 3 / 30 and 1201 * 0.1 differ by 1.4e-14 s).
#pragma once

#include <cmath>
#include <limits>

namespace buoysim {

// Far below any output interval, far above the rounding of times of a few hours.
inline constexpr double kTimeTolerance_s = 1.0e-9;

// Two times name the same instant.
inline bool sameTime(double a_s, double b_s) { return std::abs(a_s - b_s) <= kTimeTolerance_s; }

struct TimeWindow {
  double start_s = -std::numeric_limits<double>::infinity();
  double end_s = std::numeric_limits<double>::infinity();

  bool contains(double time_s) const {
    return time_s >= start_s - kTimeTolerance_s && time_s <= end_s + kTimeTolerance_s;
  }
};

}  // namespace buoysim
