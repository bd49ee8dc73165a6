#include "plot/profile_drawing.hpp"

#include <algorithm>
#include <vector>

#include "plot/direction_text.hpp"
#include "plot/plot_primitives.hpp"

namespace buoysim {
namespace {

constexpr double kSurfaceLabelScale = 0.85;

}  // namespace

ProfileHorizontal profileHorizontalAlong(double heading_deg) {
  return {"Horizontal distance from anchor along " + degreesText(heading_deg) + " (m)", "s"};
}

ProfileHorizontal profileHorizontalTowardsEachBuoy() {
  return {"Horizontal distance from anchor towards each buoy (m)", "s"};
}

ProfileHorizontal profileHorizontalOf(const ProfilePlane& plane) {
  return plane.isPlusX() ? ProfileHorizontal{} : profileHorizontalAlong(plane.heading_deg());
}

ProfileHorizontal profileHorizontalOf(std::span<const ProfilePlane> planes) {
  if (planes.empty()) return {};
  for (const ProfilePlane& plane : planes) {
    if (plane.headingX != planes.front().headingX || plane.headingY != planes.front().headingY) {
      return profileHorizontalTowardsEachBuoy();
    }
  }
  return profileHorizontalOf(planes.front());
}

AxesSpec profileAxes(const FigureStyle& style, const ProfileAxesRequest& request) {
  AxesSpec spec;
  spec.title = request.title;
  spec.xLabel = request.xLabel;
  spec.yLabel = kProfileDepthLabel;
  spec.x = padded(includeValue(request.dataX_m, 0.0), 0.04);
  const double h = request.waterDepth_m;
  const double top = std::min(request.dataZ_down_m.low(), 0.0) - 0.05 * h;
  const double bottom = std::max(request.dataZ_down_m.high(), h) + 0.06 * h;
  spec.y = {bottom, top};  // min > max: depth increases downward on the page

  const AxesMargins margins = axesMargins(style, spec);
  spec.frame = insetBox(style, request.region, margins.left_px,
                        margins.right_px + request.rightMargin_px, margins.bottom_px,
                        margins.top_px);
  if (request.equalAspect) {
    const double frameWidth_px = (spec.frame.x1 - spec.frame.x0) * style.width_px;
    const double frameHeight_px = (spec.frame.y1 - spec.frame.y0) * style.height_px;
    const double xScale = frameWidth_px / spec.x.span();
    const double zScale = frameHeight_px / spec.y.span();
    if (xScale > zScale) {
      spec.x.max = spec.x.min + frameWidth_px / zScale;  // more X shown, same frame
    } else {
      const double height = spec.y.span() * xScale / style.height_px;
      spec.frame.y0 = spec.frame.y1 - height;  // shorter frame, top aligned
    }
  }
  return spec;
}

double xPixelsPerZPixel(const FigureStyle& style, const AxesSpec& spec) {
  const double xScale = (spec.frame.x1 - spec.frame.x0) * style.width_px / spec.x.span();
  const double zScale = (spec.frame.y1 - spec.frame.y0) * style.height_px / spec.y.span();
  return xScale / zScale;
}

void drawSeaAndSeabed(PlotStream& stream, const AxesSpec& spec, double waterDepth_m) {
  plstream& pls = stream.pls();
  const FigureStyle& style = stream.style();
  const double bottom = spec.y.high();
  fillRectangle(stream, spec.x.low(), spec.x.high(), waterDepth_m, bottom,
                colour_slot::kSeabedFill);
  drawSegment(stream, spec.x.low(), waterDepth_m, spec.x.high(), waterDepth_m,
              colour_slot::kSeabedLine, 2.0 * style.axisLineWidth);
  drawSegment(stream, spec.x.low(), 0.0, spec.x.high(), 0.0, colour_slot::kSea,
              2.0 * style.axisLineWidth);

  // Labels at the right end, inside the frame: just above the surface line (smaller Z
  // is higher on the page) and in the middle of the seabed band.
  stream.setTextHeight(style.fontHeight_px * kSurfaceLabelScale);
  const double textX = spec.x.high() - 0.012 * spec.x.span();
  const double metresPerPixel =
      spec.y.span() / ((spec.frame.y1 - spec.frame.y0) * style.height_px);
  const double halfText_m = 0.6 * kSurfaceLabelScale * style.fontHeight_px * metresPerPixel;
  pls.col0(colour_slot::kSea);
  pls.ptex(textX, -1.4 * halfText_m, 1.0, 0.0, 1.0, "Mean sea surface");
  pls.col0(colour_slot::kSeabedLine);
  pls.ptex(textX, 0.5 * (waterDepth_m + bottom), 1.0, 0.0, 1.0, "Seabed");
  stream.setTextHeight(style.fontHeight_px);
  pls.col0(colour_slot::kInk);
}

void drawEnvelopeBand(PlotStream& stream, const AxesSpec& spec, const ProfileEnvelope& envelope,
                      const Rgb& colour, double alpha) {
  const EnvelopeOutline outline = envelopeOutline(envelope, xPixelsPerZPixel(stream.style(), spec));
  fillPolygon(stream, outline.x_m, outline.z_down_m, colour, alpha);
}

void drawClumpMarkers(PlotStream& stream, std::span<const double> x_m,
                      std::span<const double> z_down_m, std::span<const std::size_t> nodes) {
  std::vector<double> x, z;
  for (std::size_t node : nodes) {
    if (node >= x_m.size() || node >= z_down_m.size()) continue;
    x.push_back(x_m[node]);
    z.push_back(z_down_m[node]);
  }
  drawMarkers(stream, x, z, marker::kSquare, colour_slot::kInk, 1.0);
}

LegendEntry clumpLegendEntry(const std::string& label) {
  return symbolEntry(label, colour_slot::kInk, marker::kSquare);
}

}  // namespace buoysim
