// Mean, extremes and standard deviation of a sampled signal (Welford's update: one pass,
// no catastrophic cancellation). The paper's Tables 1-2 report these for the top tension.
// And the same of a stored series over a window of its times, with the times of the extremes.
#pragma once

#include <cstddef>
#include <limits>
#include <span>

#include "analysis/time_window.hpp"

namespace buoysim {

class RunningStatistics {
 public:
  void add(double value);
  long count() const { return count_; }
  double mean() const { return mean_; }
  double min() const { return min_; }
  double max() const { return max_; }
  // Population standard deviation of the samples (0 for fewer than two).
  double standardDeviation() const;

 private:
  long count_ = 0;
  double mean_ = 0.0;
  double sumSquares_ = 0.0;
  double min_ = std::numeric_limits<double>::infinity();
  double max_ = -std::numeric_limits<double>::infinity();
};

// A stored series over a window (the time-series figure's marks): two passes, the mean
// first, then the squares about it. The figures have always been computed so; the numbers
// differ in their last digits from RunningStatistics' one-pass update of the same samples,
// which summary.json reports.
struct WindowStatistics {
  double mean_N = 0.0;
  double max_N = 0.0;
  double min_N = 0.0;
  double std_N = 0.0;  // population standard deviation
  double timeOfMax_s = 0.0;  // the first sample at the maximum
  double timeOfMin_s = 0.0;
  std::size_t sampleCount = 0;
};
// Throws std::invalid_argument if the window holds no sample.
WindowStatistics windowStatistics(std::span<const double> time_s, std::span<const double> value_N,
                                  const TimeWindow& window);

inline constexpr double kNewtonsPerPoundForce = 4.44822;  // 1 lbf in N
inline double toPoundsForce(double force_N) { return force_N / kNewtonsPerPoundForce; }

}  // namespace buoysim
