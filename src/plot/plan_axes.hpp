// Axes of a plan view, seen from above as on a chart (MODEL.md "Three dimensions"): north
// (+X) up and east (+Y) right, so every point is passed as (east, north) = (Y, X); one
// metre as long across as up, in a square frame. The watch circle and the plan of the line
// share them. Requires plplotMutex() held only for drawing, not for planAxes.
#pragma once

#include <string_view>

#include "plot/plot_axes.hpp"

namespace buoysim {

inline constexpr const char* kPlanEastLabel = "Y (east) [m]";
inline constexpr const char* kPlanNorthLabel = "X (north) [m]";

struct PlanAxesRequest {
  AxisRange east_m;  // extent of everything drawn (padded by the caller)
  AxisRange north_m;
  PageBox region;         // part of the page for the frame and its decorations
  double right_px = 0.0;  // room beside the frame (legend, colour bar)
  double top_px = 0.0;    // room above the frame (a page title)
};

// A square frame at the top left of the region and the data ranges widened about their
// centres so that a metre takes as many pixels across as up; the same number of ticks
// on both axes, so that equal spans get equal steps.
AxesSpec planAxes(const FigureStyle& style, const PlanAxesRequest& request);

// The shorter of spec's ranges widened about its centre so that a metre takes as many
// pixels across as up in spec's frame.
void equalisePlanScales(const FigureStyle& style, AxesSpec& spec);

// Two centred lines above a plan's frame: a title and a line of numbers beneath it.
struct PlanHeading {
  double titleCentreY = 1.0;  // normalised page coordinates
  double subtitleCentreY = 1.0;
  double top_px = 0.0;  // what the heading takes of the page: PlanAxesRequest::top_px
};
PlanHeading planHeading(const FigureStyle& style);
void drawPlanHeading(PlotStream& stream, const PlanHeading& heading, std::string_view title,
                     std::string_view subtitle);

}  // namespace buoysim
