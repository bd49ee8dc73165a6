// Tension against time at the buoy (and optionally the anchor) for one run, with the
// analysis window shaded and its mean, maximum and minimum marked.
#pragma once

#include <limits>
#include <string>
#include <vector>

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

// Statistics of one series over the analysis window.
struct WindowStatistics {
  double mean_N = 0.0;
  double max_N = 0.0;
  double min_N = 0.0;
  double std_N = 0.0;  // population standard deviation
  double timeOfMax_s = 0.0;
  double timeOfMin_s = 0.0;
  std::size_t sampleCount = 0;
};
// Throws std::invalid_argument if no sample lies in [start_s, end_s].
WindowStatistics windowStatistics(const std::vector<double>& time_s,
                                  const std::vector<double>& value_N, double start_s,
                                  double end_s);

// Writes <name>.png/.svg, <name>.csv (time_s, top_tension_kN, anchor_tension_kN) and
// <name>_stats.csv (series, statistic, value_kN, time_s) with the marked statistics.
FigureFiles writeTensionTimeSeriesFigure(const FigureOutput& output,
                                         const TensionTimeSeriesFigure& figure);

}  // namespace buoysim
