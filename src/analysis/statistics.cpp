#include "analysis/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

WindowStatistics windowStatistics(std::span<const double> time_s, std::span<const double> value_N,
                                  const TimeWindow& window) {
  WindowStatistics st;
  double sum = 0.0;
  for (std::size_t i = 0; i < time_s.size() && i < value_N.size(); ++i) {
    if (!window.contains(time_s[i])) continue;
    const double v = value_N[i];
    if (st.sampleCount == 0 || v > st.max_N) {
      st.max_N = v;
      st.timeOfMax_s = time_s[i];
    }
    if (st.sampleCount == 0 || v < st.min_N) {
      st.min_N = v;
      st.timeOfMin_s = time_s[i];
    }
    sum += v;
    ++st.sampleCount;
  }
  if (st.sampleCount == 0) throw std::invalid_argument("window statistics: no sample in window");
  const double n = static_cast<double>(st.sampleCount);
  st.mean_N = sum / n;
  double sumSquares = 0.0;  // second pass: no cancellation when std << mean
  for (std::size_t i = 0; i < time_s.size() && i < value_N.size(); ++i) {
    if (!window.contains(time_s[i])) continue;
    sumSquares += (value_N[i] - st.mean_N) * (value_N[i] - st.mean_N);
  }
  st.std_N = std::sqrt(sumSquares / n);
  return st;
}

}  // namespace buoysim
