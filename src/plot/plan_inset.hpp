// A small plan view drawn inside another panel (the report video's profile panel): the
// line now seen from above, north (+X) up and east (+Y) right on equal scales as the
// watch circle (plan_axes.hpp), with the anchor, the buoy, the buoy's track over the video
// (what is still to come muted) and a scale bar, on a white card so that the panel's grid
// does not show through. Requires plplotMutex() held; restores nothing of the caller's
// viewport or window.
#pragma once

#include <cstddef>
#include <span>

#include "plot/plot_axes.hpp"
#include "plot/plot_stream.hpp"

namespace buoysim {

struct PlanInsetFrame {
  std::span<const double> nodeX_m;  // the line now: node 0 = buoy ... anchor
  std::span<const double> nodeY_m;
  std::span<const double> trackX_m;  // the buoy over the whole video
  std::span<const double> trackY_m;
  std::size_t trackNow = 0;  // samples of the track up to now
  double anchorX_m = 0.0;
  double anchorY_m = 0.0;
};

// Draws frame into box (page coordinates) with the fixed extents east_m and north_m
// (widened to equal scales). Throws std::invalid_argument if the arrays disagree.
void drawPlanInset(PlotStream& stream, const PageBox& box, AxisRange east_m, AxisRange north_m,
                   const PlanInsetFrame& frame);


}  // namespace buoysim
