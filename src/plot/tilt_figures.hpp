// The tilt time series of a spar buoy (issue 21, MODEL.md "The buoy as a rigid body",
// outputs): its tilt (the axis from the vertical) against time, the analysis window shaded as
// the tension time series shades it, the window's mean and maximum (at its time) and the
// caller's most probable maximum (MPM) marked, and the light's vertical divergence as a line
// with the share of the window the tilt spends above it (the light is then not seen at the
// horizon); below it a second panel with the freeboard of the deck, the water's level (0)
// emphasised and the band below it, awash (freeboard < 0), shaded, with the share of the window
// spent there. A pure figure writer of the vectors it is given; the statistics of the window
// are those of analysis/statistics' windowStatistics.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "plot/figure_writer.hpp"

namespace buoysim {

inline constexpr const char* kTiltTimeSeriesFigureName = "tilt_timeseries";

struct TiltTimeSeriesFigure {
  std::string sceneName;             // in the title; may be empty
  std::vector<double> time_s;        // over the run, increasing
  std::vector<double> tilt_deg;      // of the axis from the vertical, >= 0, one per time
  std::vector<double> freeboard_m;   // the deck rim's lowest point above the local water, one per time
  double analysisStart_s = 100.0;
  double analysisEnd_s = std::numeric_limits<double>::infinity();  // to the end of the run
  std::optional<double> mostProbableMaximumTilt_deg;  // the caller's MPM of the window; none: not drawn
  std::optional<double> lightDivergence_deg;          // the light's vertical divergence; none: no light
};

// Writes <name>.png/.svg, <name>.csv (time_s, tilt_deg, freeboard_m: what was given) and
// <name>_stats.csv (series, statistic, value, unit, time_s), with the rows
//   tilt: mean, max (at time_s), std, and when given mpm, light_divergence and
//         share_above_divergence (the window's samples with tilt > divergence over its samples);
//   freeboard: mean, min (at time_s), awash_share (the window's samples with freeboard < 0);
//   window: analysis_window_s ("start-end" in time_s).
// Throws std::invalid_argument, before writing anything, on fewer than two times, a tilt or
// freeboard of another length, a non-finite value, times that do not increase, a negative tilt,
// a window without a sample, or a non-finite MPM or a divergence outside [0, 90] deg.
FigureFiles writeTiltTimeSeriesFigure(const FigureOutput& output, const TiltTimeSeriesFigure& figure);

}  // namespace buoysim
