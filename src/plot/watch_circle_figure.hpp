// The watch circle (issue 9) in plan view, seen from above as on a chart: north (+X) up,
// east (+Y) right, so the horizontal axis is Y and the vertical axis is X, one metre the
// same length on both. It shows the anchor, the buoy's track, its mean position, the
// circle about the mean holding 95 % of the samples, the circle about the anchor through
// the farthest sample (dashed), and arrows for where the waves and the surface current go;
// with a sinker, its track too, its start and end marked.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/watch_circle.hpp"
#include "plot/figure_writer.hpp"

namespace buoysim {

inline constexpr const char* kWatchCircleFigureName = "watch_circle";

struct WatchCircleFigure {
  std::string sceneName;       // in the title; may be empty
  std::string topLabel = "Buoy";  // whose track it is: "Buoy" or "Fairlead"
  std::vector<double> time_s;  // the track over the analysis window
  std::vector<double> x_m;     // +X north
  std::vector<double> y_m;     // +Y east
  double anchorX_m = 0.0;
  double anchorY_m = 0.0;
  WatchCircle circle;  // computeWatchCircle of this track and anchor
  // A sinker's horizontal track at the same times (+X north, +Y east); empty: a fixed anchor.
  std::vector<double> sinkerX_m;
  std::vector<double> sinkerY_m;
  // Directions the water goes towards, from +X towards +Y (MODEL.md "Three dimensions").
  std::optional<double> waveDirection_deg;     // none: no waves
  std::optional<double> currentDirection_deg;  // at the surface; none: no current
};

// Writes <name>.png/.svg, <name>.csv with the track (time_s, x_north_m, y_east_m, and with a
// sinker sinker_x_north_m, sinker_y_east_m) and <name>_summary.csv, one row:
// anchor_x_north_m, anchor_y_east_m, max_distance_m, max_distance_time_s, mean_x_north_m,
// mean_y_east_m, mean_offset_m, mean_bearing_deg, radius95_m, samples, wave_towards_deg,
// current_towards_deg (empty cells for none).
// Throws std::invalid_argument on an empty or ragged track (a sinker's of another length), a
// circle of another sample count, or a non-finite anchor or direction.
FigureFiles writeWatchCircleFigure(const FigureOutput& output, const WatchCircleFigure& figure);

}  // namespace buoysim
