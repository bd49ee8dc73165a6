#include "plot/plan_inset.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "analysis/round_numbers.hpp"
#include "plot/plan_axes.hpp"
#include "plot/plot_legend.hpp"
#include "plot/plot_primitives.hpp"

namespace buoysim {
namespace {

constexpr int kNowSlot = colour_slot::kFamilyFirst;  // blue, as the profile now
constexpr double kTextScale = 0.75;                  // of the style's font height
constexpr double kScaleBarShare = 0.3;               // of the inset's width, at most

void validate(const PlanInsetFrame& frame) {
  if (frame.nodeX_m.size() != frame.nodeY_m.size() || frame.nodeX_m.size() < 2)
    throw std::invalid_argument("plan inset: need >= 2 nodes with one X and one Y each");
  if (frame.trackX_m.size() != frame.trackY_m.size() || frame.trackNow > frame.trackX_m.size())
    throw std::invalid_argument("plan inset: the track needs one Y per X and at most its length up to now");
}

}  // namespace

void drawPlanInset(PlotStream& stream, const PageBox& box, AxisRange east_m, AxisRange north_m,
                   const PlanInsetFrame& frame) {
  validate(frame);
  const FigureStyle& style = stream.style();
  plstream& pls = stream.pls();
  AxesSpec spec;
  spec.frame = box;
  spec.x = east_m;
  spec.y = north_m;
  equalisePlanScales(style, spec);
  const AxisRange x = drawableRange(spec.x), y = drawableRange(spec.y);
  pls.vpor(box.x0, box.x1, box.y0, box.y1);
  pls.wind(x.min, x.max, y.min, y.max);
  fillRectangle(stream, x.min, x.max, y.min, y.max, colour_slot::kBackground);

  // Seen from above, every point is (east, north) = (Y, X).
  const std::span<const double> trackEast = frame.trackY_m, trackNorth = frame.trackX_m;
  drawPolyline(stream, trackEast, trackNorth, colour_slot::kMuted, 0.5 * style.lineWidth);
  drawPolyline(stream, trackEast.first(frame.trackNow), trackNorth.first(frame.trackNow), kNowSlot,
               0.5 * style.lineWidth);
  drawPolyline(stream, frame.nodeY_m, frame.nodeX_m, kNowSlot, 0.6 * style.lineWidth);
  const double anchorEast[] = {frame.anchorY_m}, anchorNorth[] = {frame.anchorX_m};
  drawMarkers(stream, anchorEast, anchorNorth, marker::kSquare, colour_slot::kInk, 0.7);
  const double buoyEast[] = {frame.nodeY_m.front()}, buoyNorth[] = {frame.nodeX_m.front()};
  drawMarkers(stream, buoyEast, buoyNorth, marker::kCircle, colour_slot::kReference, 0.8);

  // The frame, "N ↑" at the top left and a scale bar at the bottom right.
  pls.col0(colour_slot::kInk);
  stream.setLineWidth(style.axisLineWidth);
  pls.lsty(1);
  pls.box("bc", 0.0, 0, "bc", 0.0, 0);
  stream.setTextHeight(kTextScale * style.fontHeight_px);
  pls.mtex("t", -1.3, 0.04, 0.0, "Plan, N \u2191");
  const double bar_m = roundNumberAtMost(kScaleBarShare * x.span());
  const double right = x.max - 0.05 * x.span(), base = y.min + 0.08 * y.span();
  drawSegment(stream, right - bar_m, base, right, base, colour_slot::kInk, style.axisLineWidth * 1.5);
  const std::string label = fmt::format("{:g} m", bar_m);
  pls.ptex(right - 0.5 * bar_m, base + 0.03 * y.span(), 1.0, 0.0, 0.5, label.c_str());
}

}  // namespace buoysim
