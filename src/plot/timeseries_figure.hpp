// Tension against time at the buoy (and optionally the anchor) for one run, with the
// analysis window shaded and its mean, maximum and minimum marked (analysis/statistics'
// windowStatistics).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "analysis/statistics.hpp"
#include "plot/figure_writer.hpp"

namespace buoysim {

struct TensionTimeSeriesFigure {
  std::string title;                    // the conditions of the run
  std::vector<double> time_s;
  std::vector<double> topTension_N;     // at the top (buoy or fairlead), one per time
  std::string topName = "buoy";         // what the top is, in the legend: "buoy" or "fairlead"
  std::vector<double> anchorTension_N;  // empty: not drawn
  double analysisStart_s = 100.0;
  double analysisEnd_s = std::numeric_limits<double>::infinity();  // to the end of the run
};

// Writes <name>.png/.svg, <name>.csv (time_s, top_tension_kN, anchor_tension_kN) and
// <name>_stats.csv (series, statistic, value_kN, time_s) with the marked statistics.
FigureFiles writeTensionTimeSeriesFigure(const FigureOutput& output,
                                         const TensionTimeSeriesFigure& figure);

}  // namespace buoysim
