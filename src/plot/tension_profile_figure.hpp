// One rope profile with each element coloured by its tension (viridis-like map) and a
// colour bar in kN.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "plot/figure_writer.hpp"
#include "plot/plot_axes.hpp"
#include "plot/profile_drawing.hpp"

namespace buoysim {

struct TensionProfileFigure {
  std::string title;                    // the conditions of the run
  double waterDepth_m = 60.0;
  ProfileHorizontal horizontal;         // what x_m is: X by default
  std::vector<double> x_m;              // n + 1 nodes, node 0 = buoy (X or s)
  std::vector<double> z_down_m;
  std::vector<double> elementTension_N; // n elements, element e joins node e and e + 1
  std::vector<std::size_t> clumpNodes;
  std::optional<AxisRange> tensionRange_kN;  // fixed colour scale; default: the data's range
  bool equalAspect = false;
  std::string clumpLabel = "Clump mass";
  std::vector<std::string> notes;  // lines of text under the legend's entries
};

// Writes <name>.png/.svg and <name>.csv with columns element, x_start_m, z_start_down_m,
// x_end_m, z_end_down_m, tension_kN (one row per coloured segment); s_start_m and s_end_m
// in a plane other than X.
FigureFiles writeTensionProfileFigure(const FigureOutput& output,
                                      const TensionProfileFigure& figure);

}  // namespace buoysim
