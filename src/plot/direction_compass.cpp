#include "plot/direction_compass.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "plot/plot_primitives.hpp"

namespace buoysim {
namespace {

constexpr double kCompassExtent = 1.55;   // the compass window about its centre, in arrow lengths
constexpr double kCompassLabel_em = 4.0;  // room right of the window for "E (+Y)"
constexpr double kCompassShareOfFrame = 0.42;
constexpr int kRingSegments = 360;

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// An arrow from the compass centre towards bearing_deg (0 north, 90 east).
void drawArrow(PlotStream& stream, const CompassArrow& arrow, double width_px) {
  const double east = std::sin(radians(arrow.towards_deg));
  const double north = std::cos(radians(arrow.towards_deg));
  const double head = 0.26, halfWidth = 0.11;
  const double length = arrow.length;
  const double baseEast = (length - head) * east, baseNorth = (length - head) * north;
  drawSegment(stream, 0.0, 0.0, baseEast, baseNorth, palette::familySlot(arrow.familyColour), width_px);
  const double headEast[] = {length * east, baseEast + halfWidth * north, baseEast - halfWidth * north};
  const double headNorth[] = {length * north, baseNorth - halfWidth * east, baseNorth + halfWidth * east};
  fillPolygon(stream, headEast, headNorth, palette::family(arrow.familyColour), 1.0);
}

}  // namespace

PageBox compassBox(const FigureStyle& style, const PageBox& frame) {
  const double e = style.fontHeight_px;
  const double left_px = frame.x1 * style.width_px + 1.1 * e;  // the legend's indent
  const double frameHeight_px = (frame.y1 - frame.y0) * style.height_px;
  const double label_px = kCompassLabel_em * e;
  const double side_px =
      std::max(0.0, std::min(style.width_px - left_px - label_px - e, kCompassShareOfFrame * frameHeight_px));
  return PageBox{left_px / style.width_px, (left_px + side_px + label_px) / style.width_px, frame.y0,
                 frame.y0 + side_px / style.height_px};
}

std::string compassHeading(bool waves, bool current, bool wind) {
  std::vector<std::string> names;
  if (waves) names.emplace_back("waves");
  if (current) names.emplace_back("current");
  if (wind) names.emplace_back("wind");
  std::string heading;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) heading += i + 1 == names.size() ? " and " : ", ";
    heading += names[i];
  }
  if (!heading.empty()) heading[0] = static_cast<char>(heading[0] - 'a' + 'A');
  // "Waves" is plural; the current and the wind alone are one each.
  const bool plural = names.size() > 1 || waves;
  return heading + (plural ? " go towards" : " goes towards");
}

void drawCompass(PlotStream& stream, const PageBox& box, std::span<const CompassArrow> arrows,
                 const std::string& heading) {
  plstream& pls = stream.pls();
  const FigureStyle& style = stream.style();
  pls.vpor(box.x0, box.x1, box.y0, box.y1);
  // One unit as long across as up: the label room extends the window to the right.
  const double units_per_px = 2.0 * kCompassExtent / ((box.y1 - box.y0) * style.height_px);
  const double right = -kCompassExtent + (box.x1 - box.x0) * style.width_px * units_per_px;
  pls.wind(-kCompassExtent, right, -kCompassExtent, kCompassExtent);
  std::vector<double> ringEast, ringNorth;
  for (int k = 0; k <= kRingSegments; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / kRingSegments;
    ringEast.push_back(std::sin(angle));
    ringNorth.push_back(std::cos(angle));
  }
  drawPolyline(stream, ringEast, ringNorth, colour_slot::kMuted, 1.0);
  drawSegment(stream, 0.0, -1.0, 0.0, 1.0, colour_slot::kGrid, 1.0);
  drawSegment(stream, -1.0, 0.0, 1.0, 0.0, colour_slot::kGrid, 1.0);
  pls.col0(colour_slot::kInk);
  pls.ptex(0.0, 1.25, 1.0, 0.0, 0.5, "N (+X)");
  pls.ptex(1.08, 0.0, 1.0, 0.0, 0.0, "E (+Y)");
  for (const CompassArrow& arrow : arrows) drawArrow(stream, arrow, style.lineWidth);
  pls.col0(colour_slot::kInk);
  pls.mtex("t", 0.8, 0.0, 0.0, plotText(heading).c_str());
}

}  // namespace buoysim
