#include "analysis/watch_circle.hpp"

#include "core/bearing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace buoysim {
namespace {

constexpr double kRoundOffOffset = 1e-12;  // of the largest distance: no bearing below it

void validate(std::span<const double> time_s, std::span<const double> x_m,
              std::span<const double> y_m, double anchorX_m, double anchorY_m) {
  if (time_s.empty()) throw std::invalid_argument("watch circle: the track is empty");
  if (x_m.size() != time_s.size() || y_m.size() != time_s.size()) {
    throw std::invalid_argument("watch circle: " + std::to_string(time_s.size()) + " times, " +
                                std::to_string(x_m.size()) + " x and " +
                                std::to_string(y_m.size()) + " y: need one x and y per time");
  }
  if (time_s.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw std::invalid_argument("watch circle: too many samples");
  }
  if (!std::isfinite(anchorX_m) || !std::isfinite(anchorY_m)) {
    throw std::invalid_argument("watch circle: the anchor position is not finite");
  }
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    if (!std::isfinite(time_s[i]) || !std::isfinite(x_m[i]) || !std::isfinite(y_m[i])) {
      throw std::invalid_argument("watch circle: sample " + std::to_string(i) +
                                  " has a non-finite time or position");
    }
    if (i > 0 && !(time_s[i] > time_s[i - 1])) {
      throw std::invalid_argument("watch circle: times must increase (sample " + std::to_string(i) +
                                  ")");
    }
  }
}

double mean(std::span<const double> values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

// numpy.percentile's default rule (linear between order statistics); values not empty.
double linearPercentile(std::vector<double> values, double fraction) {
  std::sort(values.begin(), values.end());
  const double h = fraction * static_cast<double>(values.size() - 1);
  const auto k = static_cast<std::size_t>(std::floor(h));
  if (k + 1 >= values.size()) return values.back();
  return values[k] + (h - static_cast<double>(k)) * (values[k + 1] - values[k]);
}

}  // namespace

WatchCircle computeWatchCircle(std::span<const double> time_s, std::span<const double> x_m,
                               std::span<const double> y_m, double anchorX_m, double anchorY_m) {
  validate(time_s, x_m, y_m, anchorX_m, anchorY_m);
  WatchCircle circle;
  circle.samples = static_cast<int>(time_s.size());
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    const double distance_m = std::hypot(x_m[i] - anchorX_m, y_m[i] - anchorY_m);
    if (i == 0 || distance_m > circle.maxDistance_m) {
      circle.maxDistance_m = distance_m;
      circle.maxDistanceTime_s = time_s[i];
    }
  }
  circle.meanX_m = mean(x_m);
  circle.meanY_m = mean(y_m);
  const double dx = circle.meanX_m - anchorX_m;
  const double dy = circle.meanY_m - anchorY_m;
  circle.meanOffset_m = std::hypot(dx, dy);
  circle.meanBearing_deg =
      circle.meanOffset_m > kRoundOffOffset * circle.maxDistance_m ? bearing_deg(dx, dy) : 0.0;

  std::vector<double> fromMean_m(time_s.size());
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    fromMean_m[i] = std::hypot(x_m[i] - circle.meanX_m, y_m[i] - circle.meanY_m);
  }
  circle.radius95_m = linearPercentile(std::move(fromMean_m), kWatchCircleFraction);
  return circle;
}

}  // namespace buoysim
