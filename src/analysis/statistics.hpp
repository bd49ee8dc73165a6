// Mean, extremes and standard deviation of a sampled signal (Welford's update: one pass,
// no catastrophic cancellation). The paper's Tables 1-2 report these for the top tension.
#pragma once

#include <limits>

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

inline constexpr double kNewtonsPerPoundForce = 4.44822;  // 1 lbf in N
inline double toPoundsForce(double force_N) { return force_N / kNewtonsPerPoundForce; }

}  // namespace buoysim
