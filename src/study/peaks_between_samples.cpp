#include "study/peaks_between_samples.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace buoysim::study {

void addPeaksAtStepsTo(nlohmann::json& statistics, const LoadPeaks& steps) {
  if (steps.steps == 0) return;
  statistics["max_at_steps_N"] = steps.max_N;
  statistics["max_at_steps_time_s"] = steps.maxTime_s;
  statistics["min_at_steps_N"] = steps.min_N;
  statistics["min_at_steps_time_s"] = steps.minTime_s;
}

std::optional<std::string> missedPeakWarning(const std::string& load, const RunningStatistics& samples,
                                             const LoadPeaks& steps, double outputInterval_s) {
  if (steps.steps == 0 || samples.count() == 0) return std::nullopt;
  const double scale_N = std::max(steps.max_N, samples.max());
  if (!(scale_N > 0.0)) return std::nullopt;
  const double missedMax_N = steps.max_N - samples.max();
  const double missedMin_N = samples.min() - steps.min_N;
  std::string missed;
  if (samples.max() > 0.0 && missedMax_N > kMissedPeakShare * samples.max())
    missed = fmt::format("it reaches {:.1f} N at t = {:.3f} s, {:.1f} % above the sampled maximum of {:.1f} N",
                         steps.max_N, steps.maxTime_s, 100.0 * missedMax_N / samples.max(), samples.max());
  else if (!(samples.max() > 0.0))  // every sample slack, the line pulled between them
    missed = fmt::format("it reaches {:.1f} N at t = {:.3f} s where every sample is 0", steps.max_N, steps.maxTime_s);
  if (missedMin_N > kMissedPeakShare * scale_N)
    missed += fmt::format("{}it falls to {:.1f} N at t = {:.3f} s, {:.1f} N below the sampled minimum of {:.1f} N",
                          missed.empty() ? "" : "; ", steps.min_N, steps.minTime_s, missedMin_N, samples.min());
  if (missed.empty()) return std::nullopt;
  return fmt::format("the output samples miss the {} between them: {}; a smaller simulation.output_dt_s (now {:g} s) "
                     "records it (max_at_steps_N and min_at_steps_N in summary.json hold the steps' values)",
                     load, missed, outputInterval_s);
}

}  // namespace buoysim::study
