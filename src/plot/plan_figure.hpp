// The mean line seen from above (issue 9), drawn for a run whose line leaves the vertical
// plane its profiles are drawn in: north (+X) up, east (+Y) right, one metre as long
// across as up, as the watch circle (plan_axes.hpp). Each element is coloured by its mean
// depth, over the band it sweeps; the anchor, the buoy and the clumps are marked, and the
// profiles' plane, seen edge-on, is a dashed line from the anchor.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "plot/figure_writer.hpp"

namespace buoysim {

inline constexpr const char* kPlanFigureName = "plan";

struct PlanFigure {
  std::string title;
  std::string subtitle;            // a line of numbers beneath the title; may be empty
  std::vector<double> x_m;         // +X north, node 0 = buoy ... anchor
  std::vector<double> y_m;         // +Y east
  std::vector<double> z_down_m;    // Z positive down: the elements' colours
  std::vector<double> offPlane_m;  // of each node from the profiles' plane (the CSV); may be empty
  double anchorX_m = 0.0;
  double anchorY_m = 0.0;
  std::vector<std::size_t> clumpNodes;
  // A closed outline (x, y) of the band the line sweeps, shaded beneath it; may be empty.
  std::vector<double> sweptX_m;
  std::vector<double> sweptY_m;
  std::string sweptLabel = "Swept over the last wave period";
  std::optional<double>
      planeHeading_deg;  // the profiles' plane (from +X towards +Y); none: not drawn
  std::string clumpLabel = "Clump mass";
  std::string topLabel = "Buoy";  // the top node's marker: "Buoy" or "Fairlead"
};

// Writes <name>.png/.svg and <name>.csv with columns node, x_north_m, y_east_m, z_down_m,
// off_plane_m (empty cells without), clump. Throws std::invalid_argument on fewer than two
// nodes, arrays of different lengths or a non-finite anchor or heading.
FigureFiles writePlanFigure(const FigureOutput& output, const PlanFigure& figure);

}  // namespace buoysim
