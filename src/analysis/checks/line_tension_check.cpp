#include "analysis/checks/line_tension_check.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "analysis/extreme_statistics.hpp"
#include "analysis/statistics.hpp"

namespace buoysim {

std::vector<SegmentTensionExtreme> segmentTensionExtremes(const MooringRecord& record,
                                                         std::span<const int> segmentOfElement, int segmentCount,
                                                         double stormDuration_s) {
  if (record.elementTension_N.size() != segmentOfElement.size())
    throw std::invalid_argument(fmt::format("segment tensions: {} element series for {} elements",
                                            record.elementTension_N.size(), segmentOfElement.size()));
  if (record.time_s.empty()) throw std::invalid_argument("segment tensions: the record holds no samples");
  std::vector<SegmentTensionExtreme> extremes(static_cast<std::size_t>(segmentCount));
  for (std::size_t e = 0; e < segmentOfElement.size(); ++e) {
    const int s = segmentOfElement[e];
    if (s < 0 || s >= segmentCount)
      throw std::invalid_argument(fmt::format("segment tensions: element {} in segment {} of {}", e, s, segmentCount));
    const std::vector<double>& series = record.elementTension_N[e];
    if (series.size() != record.time_s.size())
      throw std::invalid_argument(fmt::format("segment tensions: element {} has {} samples for {} times", e,
                                              series.size(), record.time_s.size()));
    SegmentTensionExtreme& segment = extremes[static_cast<std::size_t>(s)];
    RunningStatistics statistics;
    for (std::size_t i = 0; i < series.size(); ++i) {
      statistics.add(series[i]);
      if (segment.maxElement < 0 || series[i] > segment.max_N) {
        segment.max_N = series[i];
        segment.maxTime_s = record.time_s[i];
        segment.maxElement = static_cast<int>(e);
      }
    }
    const double zeroUpcrossing_s = meanUpcrossings(series, record.sampleInterval_s).meanPeriod_s;
    const double mpm_N = rayleighMostProbableMaximum(statistics.mean(), statistics.standardDeviation(),
                                                     zeroUpcrossing_s, stormDuration_s);
    if (segment.mpmElement < 0 || mpm_N > segment.mostProbableMaximum_N) {
      segment.mostProbableMaximum_N = mpm_N;
      segment.mpmElement = static_cast<int>(e);
    }
  }
  return extremes;
}

LineSafety checkLineSafety(std::span<const std::vector<SegmentTensionExtreme>> runs, std::span<const double> strength_N,
                           double minimumFactor, LineTensionStatistic statistic) {
  if (runs.empty()) throw std::invalid_argument("line safety: no runs");
  if (!(std::isfinite(minimumFactor) && minimumFactor > 0.0))
    throw std::invalid_argument(fmt::format("line safety: the minimum factor must be positive, not {}", minimumFactor));
  LineSafety safety;
  for (std::size_t s = 0; s < strength_N.size(); ++s) {
    if (!(std::isfinite(strength_N[s]) && strength_N[s] > 0.0))
      throw std::invalid_argument(fmt::format("line safety: segment {}'s strength must be positive, not {}", s,
                                              strength_N[s]));
    CheckLocation where;
    double worst_N = -std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < runs.size(); ++r) {
      if (runs[r].size() != strength_N.size())
        throw std::invalid_argument(fmt::format("line safety: run {} has {} segments, the line {}", r, runs[r].size(),
                                                strength_N.size()));
      const SegmentTensionExtreme& extreme = runs[r][s];
      const bool max = statistic == LineTensionStatistic::Max;
      const double tension_N = max ? extreme.max_N : extreme.mostProbableMaximum_N;
      if (tension_N <= worst_N) continue;
      worst_N = tension_N;
      where = {static_cast<int>(r), static_cast<int>(s), max ? extreme.maxElement : extreme.mpmElement,
               max ? extreme.maxTime_s : std::numeric_limits<double>::quiet_NaN()};
    }
    const double factor = worst_N > 0.0 ? strength_N[s] / worst_N : std::numeric_limits<double>::infinity();
    safety.segments.push_back({verdictOf(factor, CriterionSense::AtLeast, minimumFactor), where});
    if (s == 0 || safety.segments.back().verdict.margin < safety.governing.verdict.margin)
      safety.governing = safety.segments.back();
  }
  return safety;
}

}  // namespace buoysim
