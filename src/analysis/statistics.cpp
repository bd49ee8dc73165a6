#include "analysis/statistics.hpp"

#include <algorithm>
#include <cmath>

namespace buoysim {

void RunningStatistics::add(double value) {
  ++count_;
  const double delta = value - mean_;
  mean_ += delta / static_cast<double>(count_);
  sumSquares_ += delta * (value - mean_);
  min_ = std::min(min_, value);
  max_ = std::max(max_, value);
}

double RunningStatistics::standardDeviation() const {
  return count_ > 1 ? std::sqrt(sumSquares_ / static_cast<double>(count_)) : 0.0;
}

}  // namespace buoysim
