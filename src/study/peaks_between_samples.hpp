// A load's peaks between the output samples: the top and anchor tensions at every accepted
// integrator step (SimulationResult::topTensionAtSteps) beside the sampled statistics. A snatch
// lasts milliseconds; a record sampled every simulation.output_dt_s can miss most of it, and
// summary.json then says so instead of reporting the sampled maximum as the load's.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

#include "analysis/statistics.hpp"
#include "core/load_peaks.hpp"

namespace buoysim::study {

// A sampled maximum more than this share below the steps' maximum (or a sampled minimum more
// than this share of the maximum above the steps' minimum) is reported as missed.
inline constexpr double kMissedPeakShare = 0.01;

// summary.json's keys for the peaks at the steps (max_at_steps_N, its time, min_at_steps_N, its
// time); nothing when no step fell in the window.
void addPeaksAtStepsTo(nlohmann::json& statistics, const LoadPeaks& steps);

// The warning for a load whose samples miss its peaks at the steps by more than
// kMissedPeakShare, naming the load, the values, their times and the output interval.
std::optional<std::string> missedPeakWarning(const std::string& load, const RunningStatistics& samples,
                                             const LoadPeaks& steps, double outputInterval_s);

}  // namespace buoysim::study
