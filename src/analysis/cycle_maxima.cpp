#include "analysis/cycle_maxima.hpp"

#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace buoysim {

double CycleMaxima::meanMaximum() const {
  if (maximum.empty()) return std::numeric_limits<double>::quiet_NaN();
  return std::accumulate(maximum.begin(), maximum.end(), 0.0) / static_cast<double>(maximum.size());
}

CycleMaxima cycleMaxima(std::span<const double> time_s, std::span<const double> value, double period_s,
                        const TimeWindow& window, double origin_s) {
  if (time_s.size() != value.size())
    throw std::invalid_argument("cycleMaxima: one value per time is needed");
  if (!(period_s > 0.0) || !std::isfinite(period_s))
    throw std::invalid_argument("cycleMaxima: the period must be positive and finite");
  for (std::size_t i = 1; i < time_s.size(); ++i)
    if (time_s[i] < time_s[i - 1]) throw std::invalid_argument("cycleMaxima: the times must increase");

  CycleMaxima result;
  result.period_s = period_s;
  if (!std::isfinite(window.start_s) || !std::isfinite(window.end_s)) return result;
  // The whole cycles k = first .. last - 1, each start computed as origin + k T (no running
  // sum, so that a boundary lands on the grid's times to rounding).
  const double tolerance = kTimeTolerance_s / period_s;
  const double first = std::ceil((window.start_s - origin_s) / period_s - tolerance);
  const double last = std::floor((window.end_s - origin_s) / period_s + tolerance);
  if (!(last > first)) return result;
  const auto cycles = static_cast<std::size_t>(last - first);
  std::vector<double> maximum(cycles, -std::numeric_limits<double>::infinity());
  std::vector<double> maximumTime_s(cycles, 0.0);
  std::vector<bool> sampled(cycles, false);
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    const double k = std::floor((time_s[i] - origin_s) / period_s + tolerance) - first;
    if (!(k >= 0.0) || !(k < static_cast<double>(cycles))) continue;
    const auto c = static_cast<std::size_t>(k);
    if (!sampled[c] || value[i] > maximum[c]) {
      maximum[c] = value[i];
      maximumTime_s[c] = time_s[i];
      sampled[c] = true;
    }
  }
  for (std::size_t c = 0; c < cycles; ++c) {
    if (!sampled[c]) continue;
    result.start_s.push_back(origin_s + (first + static_cast<double>(c)) * period_s);
    result.maximum.push_back(maximum[c]);
    result.maximumTime_s.push_back(maximumTime_s[c]);
  }
  return result;
}

}  // namespace buoysim
