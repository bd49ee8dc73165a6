#include "analysis/extreme_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace buoysim {

namespace {
constexpr double kEulerGamma = 0.57721566490153286;
}

Upcrossings meanUpcrossings(std::span<const double> samples, double sampleInterval_s) {
  Upcrossings result;
  if (samples.size() < 2) return result;
  const double mean = std::accumulate(samples.begin(), samples.end(), 0.0) / static_cast<double>(samples.size());
  double firstCrossing_s = 0.0, lastCrossing_s = 0.0, peak = 0.0;
  for (size_t i = 0; i + 1 < samples.size(); ++i) {
    peak = std::max(peak, samples[i]);
    if (!(samples[i] < mean && samples[i + 1] >= mean)) continue;
    // The crossing time, linear between the two samples.
    const double crossing_s =
        sampleInterval_s * (static_cast<double>(i) + (mean - samples[i]) / (samples[i + 1] - samples[i]));
    if (result.count == 0)
      firstCrossing_s = crossing_s;
    else
      result.peaks.push_back(peak);
    lastCrossing_s = crossing_s;
    peak = samples[i + 1];
    ++result.count;
  }
  if (result.count >= 2) result.meanPeriod_s = (lastCrossing_s - firstCrossing_s) / (result.count - 1);
  return result;
}

// MODEL.md "Irregular seas": the most probable maximum of a storm of duration T_s.
double rayleighMostProbableMaximum(double mean, double standardDeviation, double zeroUpcrossingPeriod_s,
                                   double stormDuration_s) {
  if (!(zeroUpcrossingPeriod_s > 0.0) || !(stormDuration_s > zeroUpcrossingPeriod_s)) return mean;
  return mean + standardDeviation * std::sqrt(2.0 * std::log(stormDuration_s / zeroUpcrossingPeriod_s));
}

double rayleighExceedance(double x, double mean, double standardDeviation) {
  if (x <= mean) return 1.0;
  if (!(standardDeviation > 0.0)) return 0.0;
  const double r = (x - mean) / standardDeviation;
  return std::exp(-0.5 * r * r);
}

double GumbelFit::quantile(double probability) const { return location - scale * std::log(-std::log(probability)); }

GumbelFit fitGumbelByMoments(std::span<const double> maxima) {
  GumbelFit fit;
  fit.samples = static_cast<int>(maxima.size());
  if (maxima.empty()) return fit;
  const double n = static_cast<double>(maxima.size());
  const double mean = std::accumulate(maxima.begin(), maxima.end(), 0.0) / n;
  double squares = 0.0;
  for (double value : maxima) squares += (value - mean) * (value - mean);
  const double deviation = maxima.size() > 1 ? std::sqrt(squares / (n - 1.0)) : 0.0;
  fit.scale = deviation * std::sqrt(6.0) / std::numbers::pi;
  fit.location = mean - kEulerGamma * fit.scale;
  return fit;
}

}  // namespace buoysim
