#include "plot/plan_axes.hpp"

#include <algorithm>
#include <string>

namespace buoysim {
namespace {

constexpr int kTicks = 7;

// range widened about its centre to span (a wider range is kept).
AxisRange centredWith(AxisRange range, double span) {
  if (range.span() >= span) return range;
  const double centre = 0.5 * (range.low() + range.high());
  return {centre - 0.5 * span, centre + 0.5 * span};
}

}  // namespace

void equalisePlanScales(const FigureStyle& style, AxesSpec& spec) {
  const double width_px = (spec.frame.x1 - spec.frame.x0) * style.width_px;
  const double height_px = (spec.frame.y1 - spec.frame.y0) * style.height_px;
  const double metresPerPixel = std::max(spec.x.span() / width_px, spec.y.span() / height_px);
  spec.x = centredWith(spec.x, metresPerPixel * width_px);
  spec.y = centredWith(spec.y, metresPerPixel * height_px);
}

AxesSpec planAxes(const FigureStyle& style, const PlanAxesRequest& request) {
  AxesSpec spec;
  spec.xLabel = kPlanEastLabel;
  spec.yLabel = kPlanNorthLabel;
  spec.targetTicksX = kTicks;
  spec.targetTicksY = kTicks;
  spec.x = request.east_m;
  spec.y = request.north_m;
  // Twice: the left margin follows the tick labels of the equalised range.
  for (int pass = 0; pass < 2; ++pass) {
    const AxesMargins margins = axesMargins(style, spec);
    PageBox frame =
        insetBox(style, request.region, margins.left_px, margins.right_px + request.right_px,
                 margins.bottom_px, request.top_px);
    const double side_px =
        std::min((frame.x1 - frame.x0) * style.width_px, (frame.y1 - frame.y0) * style.height_px);
    frame.x1 = frame.x0 + side_px / style.width_px;
    frame.y0 = frame.y1 - side_px / style.height_px;
    spec.frame = frame;
    spec.x = request.east_m;
    spec.y = request.north_m;
    equalisePlanScales(style, spec);
  }
  return spec;
}

PlanHeading planHeading(const FigureStyle& style) {
  const double e = style.fontHeight_px;
  PlanHeading heading;
  heading.titleCentreY = 1.0 - e * (0.7 + 0.5 * style.titleScale) / style.height_px;
  heading.subtitleCentreY = 1.0 - e * (0.7 + style.titleScale + 0.6 + 0.5) / style.height_px;
  heading.top_px = e * (0.7 + style.titleScale + 0.6 + 1.0 + 1.1);
  return heading;
}

void drawPlanHeading(PlotStream& stream, const PlanHeading& heading, std::string_view title,
                     std::string_view subtitle) {
  drawPageTitle(stream, title, heading.titleCentreY);
  stream.pls().ptex(0.5, heading.subtitleCentreY, 1.0, 0.0, 0.5, plotText(subtitle).c_str());
}

}  // namespace buoysim
