// The range graph (as OrcaFlex users know it): minimum, mean and maximum effective
// tension against arc length along the rope over the analysis window.
#pragma once

#include <string>
#include <vector>

#include "plot/figure_writer.hpp"

namespace buoysim {

struct TensionRangeFigure {
  std::string title;                   // the conditions and the window
  std::vector<double> arcLength_m;     // from the buoy, e.g. element midpoints (unstretched)
  std::vector<double> minTension_N;
  std::vector<double> meanTension_N;
  std::vector<double> maxTension_N;
  std::vector<double> clumpArcLength_m;  // marked by vertical lines
  std::string clumpLabel = "Clump mass";
};

// Writes <name>.png/.svg and <name>.csv (arc_length_m, min_tension_kN, mean_tension_kN,
// max_tension_kN).
FigureFiles writeTensionRangeFigure(const FigureOutput& output, const TensionRangeFigure& figure);

}  // namespace buoysim
