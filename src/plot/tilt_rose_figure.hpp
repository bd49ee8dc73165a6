// The tilt rose of a spar buoy (issue 21): where and how far its axis leaned over the analysis
// window, seen from above as on a chart, north (+X) up and east (+Y) right (MODEL.md "Three
// dimensions": bearings from +X towards +Y). Each sample is a point at its heel direction (the
// bearing the axis leans towards) at a radius of its tilt; the figure draws their density, a
// 2-D histogram in sectors of kTiltRoseSector_deg centred on 0, 10, ..., 350 deg and in rings of
// tilt, coloured with viridis by the share of the samples in each cell (empty cells stay white),
// the mean heel direction, the rings labelled in degrees of tilt, the light's vertical divergence
// as a dashed ring, and arrows for where the waves, the current and the wind go, on the compass
// the watch circle draws (plot/direction_compass.hpp). A pure figure writer of the vectors it
// is given.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "plot/figure_writer.hpp"

namespace buoysim {

inline constexpr const char* kTiltRoseFigureName = "tilt_rose";
inline constexpr double kTiltRoseSector_deg = 10.0;

struct TiltRoseFigure {
  std::string sceneName;                       // in the title; may be empty
  std::vector<double> time_s;                  // the analysis window's samples
  std::vector<double> heelDirection_deg;       // the bearing the axis leans towards, from +X towards +Y
  std::vector<double> tilt_deg;                // of the axis from the vertical, >= 0
  std::optional<double> waveDirection_deg;     // where each goes, from +X towards +Y; none: no arrow
  std::optional<double> currentDirection_deg;  // at the surface
  std::optional<double> windDirection_deg;
  std::optional<double> lightDivergence_deg;   // the dashed ring; none: no light
};

// Writes <name>.png/.svg, <name>.csv with the sector counts, one row a cell of every sector and
// ring (empty ones too): direction_centre_deg, direction_from_deg, direction_to_deg (a sector
// holds the bearings in [from, to), 355-5 for north), tilt_from_deg, tilt_to_deg (a ring holds
// [from, to); the outer ring its outer edge too), samples, share_pct; and <name>_summary.csv,
// one row: samples, time_from_s, time_to_s, ring_step_deg, mean_tilt_deg, max_tilt_deg,
// mean_heel_direction_deg and mean_lean_deg (the bearing and radius of the samples' centroid in
// the rose's plane; an empty direction when it is at the centre), wave_towards_deg,
// current_towards_deg, wind_towards_deg and light_divergence_deg (empty cells for none).
// The rings are a 1-2-5 step of tilt, about six of them out to the larger of the largest tilt
// and the divergence.
// Throws std::invalid_argument, before writing anything, on no sample, a heel direction or tilt
// of another length than the times, a non-finite value, a negative tilt, a non-finite direction
// or a divergence outside [0, 90] deg.
FigureFiles writeTiltRoseFigure(const FigureOutput& output, const TiltRoseFigure& figure);

}  // namespace buoysim
