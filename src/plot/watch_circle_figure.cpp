#include "plot/watch_circle_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "plot/direction_compass.hpp"
#include "plot/direction_text.hpp"
#include "plot/plan_axes.hpp"
#include "plot/plot_legend.hpp"
#include "plot/plot_primitives.hpp"

namespace buoysim {
namespace {

// On the page the horizontal axis is east (Y) and the vertical axis north (X): every
// point below is passed as (east, north).
constexpr int kTrackSlot = colour_slot::kFamilyFirst;     // blue
constexpr int kMeanSlot = colour_slot::kFamilyFirst + 3;  // reddish purple
constexpr int kSinkerSlot = colour_slot::kFamilyFirst + 5;  // vermillion
constexpr double kSinkerMarkScale = 0.8;  // its start and end marks, beside the anchor's square
constexpr double kTrackWidth = 0.4;  // of the style's line width: a dense track stays legible
constexpr double kCircleWidth = 0.8;
constexpr int kCircleSegments = 360;
// A track that reaches less than kZoomBelow of the watch circle's radius from its mean is a
// speck on the page: an inset shows it about the mean, holding its reach kZoomMargin times,
// in a square of half side kZoomHalfSide radii on the side of the anchor away from the mean,
// kZoomClearance radii clear of the anchor.
constexpr double kZoomBelow = 0.1;
constexpr double kZoomHalfSide = 0.4;
constexpr double kZoomClearance = 0.06;
constexpr double kZoomMargin = 1.3;
constexpr const char* kZoomTitle = "Near the mean position";
constexpr int kZoomTicks = 3;
constexpr int kZoomArcPoints = 200;

// Three significant figures for a few metres, whole metres beyond 100.
std::string metresText(double metres) {
  const double size = std::abs(metres);
  const int decimals = size >= 100.0 ? 0 : size >= 10.0 ? 1 : 2;
  char text[32];
  std::snprintf(text, sizeof text, "%.*f m", decimals, metres);
  return text;
}

struct Polyline {
  std::vector<double> east_m, north_m;
};

Polyline circleAbout(double north_m, double east_m, double radius_m) {
  Polyline circle;
  for (int k = 0; k <= kCircleSegments; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / kCircleSegments;
    circle.east_m.push_back(east_m + radius_m * std::sin(angle));
    circle.north_m.push_back(north_m + radius_m * std::cos(angle));
  }
  return circle;
}

void validate(const WatchCircleFigure& figure) {
  const std::size_t n = figure.time_s.size();
  if (n == 0 || figure.x_m.size() != n || figure.y_m.size() != n) {
    throw std::invalid_argument("watch circle figure: need >= 1 time and one x and y per time");
  }
  if (figure.sinkerY_m.size() != figure.sinkerX_m.size() ||
      (!figure.sinkerX_m.empty() && figure.sinkerX_m.size() != n)) {
    throw std::invalid_argument("watch circle figure: a sinker's track needs one x and y per time");
  }
  if (figure.circle.samples != static_cast<long long>(n)) {
    throw std::invalid_argument("watch circle figure: the circle was computed from " +
                                std::to_string(figure.circle.samples) + " samples, the track has " +
                                std::to_string(n));
  }
  if (!std::isfinite(figure.anchorX_m) || !std::isfinite(figure.anchorY_m)) {
    throw std::invalid_argument("watch circle figure: the anchor position is not finite");
  }
  for (const std::optional<double>& direction :
       {figure.waveDirection_deg, figure.currentDirection_deg}) {
    if (direction && !std::isfinite(*direction)) {
      throw std::invalid_argument("watch circle figure: a direction is not finite");
    }
  }
}

bool hasSinker(const WatchCircleFigure& figure) { return !figure.sinkerX_m.empty(); }

// How far the sinker went from where the track starts: drawn at the chart's scale, a drag of a
// few decimetres hides under the anchor's square, so the legend says it.
double sinkerExcursion_m(const WatchCircleFigure& figure) {
  double largest_m = 0.0;
  for (std::size_t i = 0; i < figure.sinkerX_m.size(); ++i)
    largest_m = std::max(largest_m, std::hypot(figure.sinkerX_m[i] - figure.sinkerX_m.front(),
                                               figure.sinkerY_m[i] - figure.sinkerY_m.front()));
  return largest_m;
}

CsvTable trackTable(const WatchCircleFigure& figure) {
  std::vector<CsvColumn> columns = {{"time_s", "s"}, {"x_north_m", "m"}, {"y_east_m", "m"}};
  if (hasSinker(figure)) {
    columns.insert(columns.end(), {{"sinker_x_north_m", "m"}, {"sinker_y_east_m", "m"}});
  }
  CsvTable table(std::move(columns));
  std::vector<double> row;
  for (std::size_t i = 0; i < figure.time_s.size(); ++i) {
    row = {figure.time_s[i], figure.x_m[i], figure.y_m[i]};
    if (hasSinker(figure)) {
      row.insert(row.end(), {figure.sinkerX_m[i], figure.sinkerY_m[i]});
    }
    table.addNumericRow(row);
  }
  return table;
}

std::string optionalCell(const std::optional<double>& direction_deg) {
  return direction_deg ? CsvTable::formatNumber(normalisedDegrees(*direction_deg)) : std::string();
}

CsvTable summaryTable(const WatchCircleFigure& figure) {
  CsvTable table({{"anchor_x_north_m", "m"},
                  {"anchor_y_east_m", "m"},
                  {"max_distance_m", "m"},
                  {"max_distance_time_s", "s"},
                  {"mean_x_north_m", "m"},
                  {"mean_y_east_m", "m"},
                  {"mean_offset_m", "m"},
                  {"mean_bearing_deg", "deg"},
                  {"radius95_m", "m"},
                  {"samples", "-"},
                  {"wave_towards_deg", "deg"},
                  {"current_towards_deg", "deg"}});
  const WatchCircle& c = figure.circle;
  std::vector<std::string> cells;
  for (double value : {figure.anchorX_m, figure.anchorY_m, c.maxDistance_m, c.maxDistanceTime_s,
                       c.meanX_m, c.meanY_m, c.meanOffset_m, c.meanBearing_deg, c.radius95_m}) {
    cells.push_back(CsvTable::formatNumber(value));
  }
  cells.push_back(std::to_string(c.samples));
  cells.push_back(optionalCell(figure.waveDirection_deg));
  cells.push_back(optionalCell(figure.currentDirection_deg));
  table.addRow(std::move(cells));
  return table;
}

std::vector<LegendEntry> legendOf(const WatchCircleFigure& figure, const FigureStyle& style) {
  const WatchCircle& c = figure.circle;
  std::vector<LegendEntry> entries = {
      symbolEntry("Anchor", colour_slot::kInk, marker::kSquare),
      lineEntry(figure.topLabel + " track", kTrackSlot, kTrackWidth * style.lineWidth),
      symbolEntry("Mean position", kMeanSlot, marker::kCircle),
      lineEntry("R95 = " + metresText(c.radius95_m) + ": holds 95 % of the samples", kMeanSlot,
                kCircleWidth * style.lineWidth),
      lineEntry("Max. distance from the anchor, " + metresText(c.maxDistance_m), colour_slot::kInk,
                kCircleWidth * style.lineWidth, line_style::kLongDash)};
  if (hasSinker(figure)) {  // after the buoy's track
    entries.insert(
        entries.begin() + 2,
        {lineEntry("Sinker track: at most " + metresText(sinkerExcursion_m(figure)) + " from its start", kSinkerSlot,
                   kCircleWidth * style.lineWidth),
         symbolEntry("Sinker at the start", kSinkerSlot, marker::kOpenDiamond, kSinkerMarkScale),
         symbolEntry("Sinker at the end", kSinkerSlot, marker::kDiamond, kSinkerMarkScale)});
  }
  if (figure.waveDirection_deg) {
    entries.push_back(lineEntry("Waves → " + degreesText(*figure.waveDirection_deg),
                                palette::familySlot(kCompassWaveColour), style.lineWidth));
  }
  if (figure.currentDirection_deg) {
    entries.push_back(
        lineEntry("Current → " + degreesText(*figure.currentDirection_deg) + " (surface)",
                  palette::familySlot(kCompassCurrentColour), style.lineWidth));
  }
  return entries;
}

std::string titleOf(const WatchCircleFigure& figure) {
  const std::string of = figure.sceneName.empty() ? "" : " of " + figure.sceneName;
  return "Watch circle" + of + ", seen from above (north +X up, east +Y right)";
}

std::string numbersOf(const WatchCircle& c) {
  char time[32];
  std::snprintf(time, sizeof time, "%.1f s", c.maxDistanceTime_s);
  return "Max. distance " + metresText(c.maxDistance_m) + " at t = " + time +
         "   ·   mean offset " + metresText(c.meanOffset_m) + " at bearing " +
         degreesText(c.meanBearing_deg) + "   ·   R95 = " + metresText(c.radius95_m) + "   ·   " +
         std::to_string(c.samples) + (c.samples == 1 ? " sample" : " samples");
}

struct PlanLayout {
  AxesSpec axes;
  std::optional<PageBox> compass;  // beside the frame, below the legend; none without arrows
                                   // (a square window with room for a label on its right)
  PlanHeading heading;             // the title and the numbers above the frame
};

PlanLayout planLayout(const FigureStyle& style, const WatchCircleFigure& figure, double legend_px) {
  const WatchCircle& c = figure.circle;
  // Everything drawn: the track, the circle about the anchor (which holds the track) and
  // the one about the mean.
  const double east[] = {figure.anchorY_m - c.maxDistance_m, figure.anchorY_m + c.maxDistance_m,
                         c.meanY_m - c.radius95_m, c.meanY_m + c.radius95_m};
  const double north[] = {figure.anchorX_m - c.maxDistance_m, figure.anchorX_m + c.maxDistance_m,
                          c.meanX_m - c.radius95_m, c.meanX_m + c.radius95_m};

  PlanLayout layout;
  layout.heading = planHeading(style);
  // A square frame, top left: the circle about the anchor fills it.
  layout.axes = planAxes(style, {padded(rangeOf({east, figure.y_m, figure.sinkerY_m}), 0.06),
                                 padded(rangeOf({north, figure.x_m, figure.sinkerX_m}), 0.06),
                                 {},
                                 legend_px,
                                 layout.heading.top_px});
  if (figure.waveDirection_deg || figure.currentDirection_deg) layout.compass = compassBox(style, layout.axes.frame);
  return layout;
}

// How far the track and its 95 % circle reach from the mean position.
double reachFromMean_m(const WatchCircleFigure& figure) {
  const WatchCircle& c = figure.circle;
  double reach_m = c.radius95_m;
  for (std::size_t i = 0; i < figure.x_m.size(); ++i) {
    reach_m = std::max(reach_m, std::hypot(figure.x_m[i] - c.meanX_m, figure.y_m[i] - c.meanY_m));
  }
  return reach_m;
}

// Where the inset goes on the page (none when the track is large enough to see), and the
// half side of the square it shows about the mean, in metres.
struct Zoom {
  PageBox box;
  double halfSide_m = 0.0;
};
std::optional<Zoom> zoomOf(const AxesSpec& spec, const WatchCircleFigure& figure) {
  const WatchCircle& c = figure.circle;
  const double radius_m = c.maxDistance_m;
  const double reach_m = reachFromMean_m(figure);
  if (!(radius_m > 0.0) || c.meanOffset_m < 0.5 * radius_m || reach_m >= kZoomBelow * radius_m) {
    return std::nullopt;
  }
  const double awayEast = -(c.meanY_m - figure.anchorY_m) / c.meanOffset_m;
  const double awayNorth = -(c.meanX_m - figure.anchorX_m) / c.meanOffset_m;
  const double half_m = kZoomHalfSide * radius_m;
  // Far enough along the way away from the mean for the square to clear the anchor.
  const double distance_m =
      (half_m + kZoomClearance * radius_m) / std::max(std::abs(awayEast), std::abs(awayNorth));
  const double centreEast = figure.anchorY_m + distance_m * awayEast;
  const double centreNorth = figure.anchorX_m + distance_m * awayNorth;
  const auto pageX = [&spec](double east_m) {
    return spec.frame.x0 +
           (east_m - spec.x.min) / (spec.x.max - spec.x.min) * (spec.frame.x1 - spec.frame.x0);
  };
  const auto pageY = [&spec](double north_m) {
    return spec.frame.y0 +
           (north_m - spec.y.min) / (spec.y.max - spec.y.min) * (spec.frame.y1 - spec.frame.y0);
  };
  return Zoom{{pageX(centreEast - half_m), pageX(centreEast + half_m), pageY(centreNorth - half_m),
               pageY(centreNorth + half_m)},
              std::max(kZoomMargin * reach_m, 1.0e-3)};
}

// The inset's axes and its card: a square frame (equal spans about the mean: one metre as
// long across as up) as large as the room the zoom gives, with tight margins for the tick
// labels and a line of title, the card shrunk round them and centred in that room.
struct ZoomLayout {
  AxesSpec axes;
  PageBox card;
};
ZoomLayout zoomLayout(const FigureStyle& style, const Zoom& zoom, const WatchCircle& c) {
  ZoomLayout layout;
  AxesSpec& spec = layout.axes;
  spec.x = {c.meanY_m - zoom.halfSide_m, c.meanY_m + zoom.halfSide_m};
  spec.y = {c.meanX_m - zoom.halfSide_m, c.meanX_m + zoom.halfSide_m};
  spec.targetTicksX = kZoomTicks;
  spec.targetTicksY = kZoomTicks;
  const double e = style.fontHeight_px;
  const double left_px = e * (1.1 + tickLabelWidth_em(spec.y, kZoomTicks)), right_px = 0.9 * e;
  const double bottom_px = 2.0 * e, top_px = 1.7 * e;
  const double side_px =
      std::min((zoom.box.x1 - zoom.box.x0) * style.width_px - left_px - right_px,
               (zoom.box.y1 - zoom.box.y0) * style.height_px - bottom_px - top_px);
  const double title_px = (textWidth_em(kZoomTitle) + 1.0) * e;
  const double cardWidth = std::max(left_px + side_px + right_px, title_px) / style.width_px;
  const double cardHeight = (bottom_px + side_px + top_px) / style.height_px;
  const double centreX = 0.5 * (zoom.box.x0 + zoom.box.x1),
               centreY = 0.5 * (zoom.box.y0 + zoom.box.y1);
  layout.card = {centreX - 0.5 * cardWidth, centreX + 0.5 * cardWidth, centreY - 0.5 * cardHeight,
                 centreY + 0.5 * cardHeight};
  const double spare = cardWidth - (left_px + side_px + right_px) / style.width_px;
  spec.frame = insetBox(style, layout.card, left_px + 0.5 * spare * style.width_px,
                        right_px + 0.5 * spare * style.width_px, bottom_px, top_px);
  return layout;
}

// The arc of the circle about (north, east) through the window of half side half_m about
// (aroundNorth, aroundEast), finely enough to look round at the inset's scale.
Polyline arcNear(double north_m, double east_m, double radius_m, double aroundNorth_m,
                 double aroundEast_m, double half_m) {
  Polyline arc;
  if (!(radius_m > 0.0)) return arc;
  const double centreAngle = std::atan2(aroundEast_m - east_m, aroundNorth_m - north_m);
  const double span = std::min(std::numbers::pi, 2.0 * half_m / radius_m);
  for (int k = 0; k <= kZoomArcPoints; ++k) {
    const double angle = centreAngle + span * (2.0 * k / kZoomArcPoints - 1.0);
    arc.east_m.push_back(east_m + radius_m * std::sin(angle));
    arc.north_m.push_back(north_m + radius_m * std::cos(angle));
  }
  return arc;
}

// In the axes' window: the circle about the anchor through the farthest sample (dashed, or
// the arc of it that an inset shows), the track, the circle about the mean holding 95 % of
// the samples and the mean position.
void drawTrack(PlotStream& stream, const WatchCircleFigure& figure, const Polyline& farthest,
               double meanMarkerScale) {
  const FigureStyle& style = stream.style();
  const WatchCircle& c = figure.circle;
  drawPolyline(stream, farthest.east_m, farthest.north_m, colour_slot::kInk,
               kCircleWidth * style.lineWidth, line_style::kLongDash);
  drawPolyline(stream, figure.y_m, figure.x_m, kTrackSlot, kTrackWidth * style.lineWidth);
  const Polyline watch = circleAbout(c.meanX_m, c.meanY_m, c.radius95_m);
  drawPolyline(stream, watch.east_m, watch.north_m, kMeanSlot, kCircleWidth * style.lineWidth);
  const double meanEast[] = {c.meanY_m}, meanNorth[] = {c.meanX_m};
  drawMarkers(stream, meanEast, meanNorth, marker::kCircle, kMeanSlot, meanMarkerScale);
}

// A sinker's track, over the anchor's square it starts on, and its first and last place.
void drawSinkerTrack(PlotStream& stream, const WatchCircleFigure& figure) {
  drawPolyline(stream, figure.sinkerY_m, figure.sinkerX_m, kSinkerSlot,
               kCircleWidth * stream.style().lineWidth);
  const double startEast[] = {figure.sinkerY_m.front()}, startNorth[] = {figure.sinkerX_m.front()};
  drawMarkers(stream, startEast, startNorth, marker::kOpenDiamond, kSinkerSlot, kSinkerMarkScale);
  const double endEast[] = {figure.sinkerY_m.back()}, endNorth[] = {figure.sinkerX_m.back()};
  drawMarkers(stream, endEast, endNorth, marker::kDiamond, kSinkerSlot, kSinkerMarkScale);
}

// The track, its mean and its 95 % circle about the mean, on a white card over the plot.
void drawZoom(PlotStream& stream, const Zoom& zoom, const WatchCircleFigure& figure) {
  plstream& pls = stream.pls();
  const FigureStyle& style = stream.style();
  const WatchCircle& c = figure.circle;
  const ZoomLayout layout = zoomLayout(style, zoom, c);
  const PageBox& card = layout.card;
  const AxesSpec& spec = layout.axes;
  pls.vpor(0.0, 1.0, 0.0, 1.0);
  pls.wind(0.0, 1.0, 0.0, 1.0);
  fillRectangle(stream, card.x0, card.x1, card.y0, card.y1, colour_slot::kBackground);
  const double cardX[] = {card.x0, card.x1, card.x1, card.x0, card.x0};
  const double cardY[] = {card.y0, card.y0, card.y1, card.y1, card.y0};
  drawPolyline(stream, cardX, cardY, colour_slot::kMuted, style.axisLineWidth);
  pls.col0(colour_slot::kInk);
  pls.ptex(0.5 * (card.x0 + card.x1), card.y1 - 0.9 * style.fontHeight_px / style.height_px, 1.0,
           0.0, 0.5, kZoomTitle);

  beginAxes(stream, spec);
  drawTrack(stream, figure,
            arcNear(figure.anchorX_m, figure.anchorY_m, c.maxDistance_m, c.meanX_m, c.meanY_m,
                    2.0 * zoom.halfSide_m),
            0.7);
  finishAxes(stream, spec);
}

// Where the waves and the surface current go, on a compass with north up.
void drawWaterCompass(PlotStream& stream, const PageBox& box, const WatchCircleFigure& figure) {
  std::vector<CompassArrow> arrows;
  if (figure.waveDirection_deg) arrows.push_back({*figure.waveDirection_deg, kCompassWaveColour, kCompassWaveLength});
  if (figure.currentDirection_deg) {
    arrows.push_back({*figure.currentDirection_deg, kCompassCurrentColour, kCompassCurrentLength});
  }
  drawCompass(stream, box, arrows,
              compassHeading(figure.waveDirection_deg.has_value(), figure.currentDirection_deg.has_value(), false));
}

void draw(PlotStream& stream, const WatchCircleFigure& figure) {
  const FigureStyle& style = stream.style();
  const WatchCircle& c = figure.circle;
  const std::vector<LegendEntry> legend = legendOf(figure, style);
  const PlanLayout layout = planLayout(style, figure, legendWidth_px(style, legend));
  const AxesSpec& spec = layout.axes;

  beginAxes(stream, spec);
  const double anchorEast[] = {figure.anchorY_m}, anchorNorth[] = {figure.anchorX_m};
  drawMarkers(stream, anchorEast, anchorNorth, marker::kSquare, colour_slot::kInk);
  drawTrack(stream, figure, circleAbout(figure.anchorX_m, figure.anchorY_m, c.maxDistance_m), 1.0);
  if (hasSinker(figure)) drawSinkerTrack(stream, figure);
  finishAxes(stream, spec);
  if (const std::optional<Zoom> zoom = zoomOf(spec, figure)) drawZoom(stream, *zoom, figure);

  drawLegend(stream, spec.frame, legend, LegendPlacement::OutsideRight);
  if (layout.compass) drawWaterCompass(stream, *layout.compass, figure);
  drawPlanHeading(stream, layout.heading, titleOf(figure), numbersOf(c));
}

}  // namespace

FigureFiles writeWatchCircleFigure(const FigureOutput& output, const WatchCircleFigure& figure) {
  validate(figure);
  const NamedTable tables[] = {{"", trackTable(figure)}, {"summary", summaryTable(figure)}};
  return writeFigure(
      output, [&figure](PlotStream& stream) { draw(stream, figure); }, tables);
}

}  // namespace buoysim
