#include "plot/plan_figure.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "plot/colour_scale.hpp"
#include "plot/direction_text.hpp"
#include "plot/plan_axes.hpp"
#include "plot/plot_legend.hpp"
#include "plot/plot_primitives.hpp"

namespace buoysim {
namespace {

// On the page the horizontal axis is east (Y) and the vertical axis north (X): every
// point below is passed as (east, north).
constexpr double kLineWidth = 2.0;  // of the style's line width, as the tension profile
constexpr double kPlaneWidth = 0.8;
constexpr double kPlaneReach = 1.15;      // the plane's line, in the line's farthest reach
constexpr double kColourBarHeight = 0.6;  // of the frame's height
constexpr double kSweptAlpha = 0.5;

void validate(const PlanFigure& figure) {
  const std::size_t n = figure.x_m.size();
  if (n < 2 || figure.y_m.size() != n || figure.z_down_m.size() != n ||
      (!figure.offPlane_m.empty() && figure.offPlane_m.size() != n)) {
    throw std::invalid_argument(
        "plan figure: need >= 2 nodes with one x, y, z (and off-plane "
        "distance, if any) each");
  }
  if (figure.sweptX_m.size() != figure.sweptY_m.size()) {
    throw std::invalid_argument("plan figure: the swept band needs one y per x");
  }
  if (!std::isfinite(figure.anchorX_m) || !std::isfinite(figure.anchorY_m) ||
      (figure.planeHeading_deg && !std::isfinite(*figure.planeHeading_deg))) {
    throw std::invalid_argument("plan figure: the anchor or the plane's heading is not finite");
  }
}

CsvTable tableOf(const PlanFigure& figure) {
  CsvTable table({{"node", "-"},
                  {"x_north_m", "m"},
                  {"y_east_m", "m"},
                  {"z_down_m", "m"},
                  {"off_plane_m", "m"},
                  {"clump", "-"}});
  for (std::size_t i = 0; i < figure.x_m.size(); ++i) {
    const bool clump =
        std::find(figure.clumpNodes.begin(), figure.clumpNodes.end(), i) != figure.clumpNodes.end();
    table.addRow(
        {std::to_string(i), CsvTable::formatNumber(figure.x_m[i]),
         CsvTable::formatNumber(figure.y_m[i]), CsvTable::formatNumber(figure.z_down_m[i]),
         figure.offPlane_m.empty() ? std::string() : CsvTable::formatNumber(figure.offPlane_m[i]),
         clump ? "1" : "0"});
  }
  return table;
}

// The mean depth of each element, node e to e + 1.
std::vector<double> elementDepths_m(const PlanFigure& figure) {
  std::vector<double> depths;
  for (std::size_t e = 0; e + 1 < figure.z_down_m.size(); ++e) {
    depths.push_back(0.5 * (figure.z_down_m[e] + figure.z_down_m[e + 1]));
  }
  return depths;
}

// The plane's line from the anchor out past the line's farthest node: (east, north) pairs.
struct PlaneLine {
  double east[2];
  double north[2];
};
PlaneLine planeLine(const PlanFigure& figure, double heading_deg) {
  double reach_m = 0.0;
  for (std::size_t i = 0; i < figure.x_m.size(); ++i) {
    reach_m = std::max(
        reach_m, std::hypot(figure.x_m[i] - figure.anchorX_m, figure.y_m[i] - figure.anchorY_m));
  }
  const double radians = heading_deg * std::numbers::pi / 180.0;
  const double length_m = kPlaneReach * reach_m;
  return {{figure.anchorY_m, figure.anchorY_m + length_m * std::sin(radians)},
          {figure.anchorX_m, figure.anchorX_m + length_m * std::cos(radians)}};
}

std::vector<LegendEntry> legendOf(const PlanFigure& figure, const FigureStyle& style) {
  std::vector<LegendEntry> entries = {
      symbolEntry("Anchor", colour_slot::kInk, marker::kSquare),
      symbolEntry(figure.topLabel, colour_slot::kReference, marker::kCircle, 1.1)};
  if (!figure.clumpNodes.empty()) {
    entries.push_back(symbolEntry(figure.clumpLabel, colour_slot::kInk, marker::kDiamond));
  }
  if (!figure.sweptX_m.empty()) entries.push_back(boxEntry(figure.sweptLabel, colour_slot::kMuted));
  if (figure.planeHeading_deg) {
    entries.push_back(lineEntry("Profiles' plane, along " + degreesText(*figure.planeHeading_deg),
                                colour_slot::kInk, kPlaneWidth * style.lineWidth,
                                line_style::kLongDash));
  }
  return entries;
}

void draw(PlotStream& stream, const PlanFigure& figure) {
  const FigureStyle& style = stream.style();
  const std::vector<double> depths_m = elementDepths_m(figure);
  const AxisRange depthRange = rangeOf({figure.z_down_m});
  const std::vector<LegendEntry> legend = legendOf(figure, style);
  const PlanHeading heading = planHeading(style);

  std::vector<double> east = figure.y_m, north = figure.x_m;
  east.push_back(figure.anchorY_m);
  north.push_back(figure.anchorX_m);
  east.insert(east.end(), figure.sweptY_m.begin(), figure.sweptY_m.end());
  north.insert(north.end(), figure.sweptX_m.begin(), figure.sweptX_m.end());
  const std::optional<PlaneLine> plane =
      figure.planeHeading_deg ? std::optional(planeLine(figure, *figure.planeHeading_deg))
                              : std::nullopt;
  if (plane) {
    east.push_back(plane->east[1]);
    north.push_back(plane->north[1]);
  }
  PlanAxesRequest request;
  request.east_m = padded(rangeOf({east}), 0.06);
  request.north_m = padded(rangeOf({north}), 0.06);
  request.right_px = std::max(colourBarWidth_px(style, depthRange), legendWidth_px(style, legend));
  request.top_px = heading.top_px;
  const AxesSpec spec = planAxes(style, request);

  useViridisColourMap(stream);
  beginAxes(stream, spec);
  if (!figure.sweptX_m.empty()) {
    fillPolygon(stream, figure.sweptY_m, figure.sweptX_m, palette::kMuted, kSweptAlpha);
  }
  if (plane) {
    drawPolyline(stream, plane->east, plane->north, colour_slot::kInk,
                 kPlaneWidth * style.lineWidth, line_style::kLongDash);
  }
  // The bar runs from the shallowest depth at its top (viridis' yellow end) down to the
  // deepest (its purple end): the line's colours follow the bar.
  drawColouredSegments(stream, figure.y_m, figure.x_m, depths_m, reversed(depthRange),
                       kLineWidth * style.lineWidth);
  std::vector<double> clumpEast, clumpNorth;
  for (std::size_t node : figure.clumpNodes) {
    if (node >= figure.x_m.size()) continue;
    clumpEast.push_back(figure.y_m[node]);
    clumpNorth.push_back(figure.x_m[node]);
  }
  drawMarkers(stream, clumpEast, clumpNorth, marker::kDiamond, colour_slot::kInk);
  const double anchorEast[] = {figure.anchorY_m}, anchorNorth[] = {figure.anchorX_m};
  drawMarkers(stream, anchorEast, anchorNorth, marker::kSquare, colour_slot::kInk);
  const double buoyEast[] = {figure.y_m.front()}, buoyNorth[] = {figure.x_m.front()};
  drawMarkers(stream, buoyEast, buoyNorth, marker::kCircle, colour_slot::kReference, 1.1);
  finishAxes(stream, spec);

  const PageBox strip{spec.frame.x1, 1.0, spec.frame.y0, spec.frame.y1};
  drawColourBar(stream, strip, depthRange, "Depth Z (m, increasing downward)", kColourBarHeight,
                ColourBarDirection::IncreasingDownward);
  drawLegend(stream, spec.frame, legend, LegendPlacement::OutsideRightBottom);
  drawPlanHeading(stream, heading, figure.title, figure.subtitle);
}

}  // namespace

FigureFiles writePlanFigure(const FigureOutput& output, const PlanFigure& figure) {
  validate(figure);
  const NamedTable tables[] = {{"", tableOf(figure)}};
  return writeFigure(
      output, [&figure](PlotStream& stream) { draw(stream, figure); }, tables);
}

}  // namespace buoysim
