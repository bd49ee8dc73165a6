#include "plot/tilt_rose_figure.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "plot/colour_scale.hpp"
#include "plot/direction_compass.hpp"
#include "plot/direction_text.hpp"
#include "plot/plan_axes.hpp"
#include "plot/plot_legend.hpp"
#include "plot/plot_primitives.hpp"
#include "plot/tilt_samples.hpp"

namespace buoysim {
namespace {

// On the page the horizontal axis is east (Y) and the vertical axis north (X), both in degrees
// of tilt: a sample of tilt t leaning towards bearing b is at (t sin b, t cos b).
constexpr int kRoseSectors = 36;  // of kTiltRoseSector_deg
constexpr int kRoseTargetRings = 6;
constexpr int kRoseArcChords = 10;  // a sector's edge in 1-degree chords
constexpr int kRoseCircleSegments = 360;
constexpr double kRoseSpoke_deg = 30.0;       // bearing lines and their labels
constexpr double kRoseLabelGap_em = 0.5;      // the outer ring to the bearings' labels
constexpr double kRoseLabelRoom_em = 5.0;     // beyond the outer ring: the gap and "W 270°"
constexpr double kRoseColourBarHeight = 0.5;  // of the frame's height
constexpr double kRoseCompassShare = 0.42;    // of the frame's height: compassBox's side
constexpr double kRoseMeanWidth = 0.8;        // of the style's line width
constexpr double kRoseCardAlpha = 0.75;       // the ring labels' cards over the cells
constexpr double kRoseCentreless = 1e-9;      // a centroid this near the centre (of the largest tilt) has no bearing
constexpr int kRoseMeanSlot = colour_slot::kInk;
constexpr int kRoseDivergenceSlot = colour_slot::kReference;  // vermillion, as in the tilt time series

double roseRadians(double degrees) { return degrees * std::numbers::pi / 180.0; }

void validate(const TiltRoseFigure& figure) {
  checkTiltSamples("tilt rose", 1, figure.time_s, figure.tilt_deg, {"heel direction", figure.heelDirection_deg},
                   figure.lightDivergence_deg);
  for (const std::optional<double>& direction :
       {figure.waveDirection_deg, figure.currentDirection_deg, figure.windDirection_deg}) {
    if (direction && !std::isfinite(*direction)) throw std::invalid_argument("tilt rose: a direction is not finite");
  }
}

// Sector k holds the bearings in [10 k - 5, 10 k + 5): north's is 355-5.
int sectorOf(double bearing_deg) {
  const double half_deg = 0.5 * kTiltRoseSector_deg;
  return static_cast<int>(std::floor((normalisedDegrees(bearing_deg) + half_deg) / kTiltRoseSector_deg)) %
         kRoseSectors;
}

// The 2-D histogram, its rings and what the summary reports.
struct Rose {
  double ringStep_deg = 1.0;
  int ringDecimals = 0;  // of the ring labels
  int rings = 1;
  std::vector<long long> samples;  // of sector k and ring j at [k * rings + j]
  std::size_t sampleCount = 0;
  double meanTilt_deg = 0.0;
  double maxTilt_deg = 0.0;
  double meanLean_deg = 0.0;                 // the centroid's distance from the centre
  std::optional<double> meanHeelDirection_deg;  // the centroid's bearing
  double timeFrom_s = 0.0, timeTo_s = 0.0;

  double outer_deg() const { return rings * ringStep_deg; }
  long long at(int sector, int ring) const {
    return samples[static_cast<std::size_t>(sector * rings + ring)];
  }
  double share(int sector, int ring) const {
    return static_cast<double>(at(sector, ring)) / static_cast<double>(sampleCount);
  }
  long long inSector(int sector) const {
    long long count = 0;
    for (int j = 0; j < rings; ++j) count += at(sector, j);
    return count;
  }
};

Rose roseOf(const TiltRoseFigure& figure) {
  Rose rose;
  const std::size_t n = figure.time_s.size();
  rose.sampleCount = n;
  rose.maxTilt_deg = *std::max_element(figure.tilt_deg.begin(), figure.tilt_deg.end());
  rose.timeFrom_s = *std::min_element(figure.time_s.begin(), figure.time_s.end());
  rose.timeTo_s = *std::max_element(figure.time_s.begin(), figure.time_s.end());
  double outer_deg = std::max(rose.maxTilt_deg, figure.lightDivergence_deg.value_or(0.0));
  if (!(outer_deg > 0.0)) outer_deg = 1.0;  // an upright spar still gets a ring
  const TickSpacing ticks = chooseTicks(outer_deg, kRoseTargetRings);
  rose.ringStep_deg = ticks.step;
  rose.ringDecimals = ticks.decimals;
  rose.rings = std::max(1, static_cast<int>(std::ceil(outer_deg / ticks.step - 1e-9)));
  rose.samples.assign(static_cast<std::size_t>(kRoseSectors * rose.rings), 0);
  double sumTilt = 0.0, sumNorth = 0.0, sumEast = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double tilt = figure.tilt_deg[i], bearing = roseRadians(figure.heelDirection_deg[i]);
    const int ring = std::min(rose.rings - 1, static_cast<int>(std::floor(tilt / rose.ringStep_deg)));
    ++rose.samples[static_cast<std::size_t>(sectorOf(figure.heelDirection_deg[i]) * rose.rings + ring)];
    sumTilt += tilt;
    sumNorth += tilt * std::cos(bearing);
    sumEast += tilt * std::sin(bearing);
  }
  const auto count = static_cast<double>(n);
  rose.meanTilt_deg = sumTilt / count;
  rose.meanLean_deg = std::hypot(sumNorth, sumEast) / count;
  if (rose.meanLean_deg > kRoseCentreless * rose.maxTilt_deg) {
    rose.meanHeelDirection_deg = normalisedDegrees(std::atan2(sumEast, sumNorth) * 180.0 / std::numbers::pi);
  }
  return rose;
}

double largestShare(const Rose& rose) {
  const long long most = *std::max_element(rose.samples.begin(), rose.samples.end());
  return static_cast<double>(most) / static_cast<double>(rose.sampleCount);
}

std::string roseCell(const std::optional<double>& value) {
  return value ? CsvTable::formatNumber(*value) : std::string();
}
std::string roseDirectionCell(const std::optional<double>& direction_deg) {
  return roseCell(direction_deg ? std::optional(normalisedDegrees(*direction_deg)) : std::nullopt);
}

CsvTable cellTable(const Rose& rose) {
  CsvTable table({{"direction_centre_deg", "deg"},
                  {"direction_from_deg", "deg"},
                  {"direction_to_deg", "deg"},
                  {"tilt_from_deg", "deg"},
                  {"tilt_to_deg", "deg"},
                  {"samples", "-"},
                  {"share_pct", "%"}});
  for (int k = 0; k < kRoseSectors; ++k) {
    const double centre_deg = k * kTiltRoseSector_deg;
    for (int j = 0; j < rose.rings; ++j) {
      table.addRow({CsvTable::formatNumber(centre_deg),
                    CsvTable::formatNumber(normalisedDegrees(centre_deg - 0.5 * kTiltRoseSector_deg)),
                    CsvTable::formatNumber(centre_deg + 0.5 * kTiltRoseSector_deg),
                    CsvTable::formatNumber(j * rose.ringStep_deg), CsvTable::formatNumber((j + 1) * rose.ringStep_deg),
                    std::to_string(rose.at(k, j)), CsvTable::formatNumber(100.0 * rose.share(k, j))});
    }
  }
  return table;
}

CsvTable summaryTable(const TiltRoseFigure& figure, const Rose& rose) {
  CsvTable table({{"samples", "-"},
                  {"time_from_s", "s"},
                  {"time_to_s", "s"},
                  {"ring_step_deg", "deg"},
                  {"mean_tilt_deg", "deg"},
                  {"max_tilt_deg", "deg"},
                  {"mean_heel_direction_deg", "deg"},
                  {"mean_lean_deg", "deg"},
                  {"wave_towards_deg", "deg"},
                  {"current_towards_deg", "deg"},
                  {"wind_towards_deg", "deg"},
                  {"light_divergence_deg", "deg"}});
  table.addRow({std::to_string(rose.sampleCount), CsvTable::formatNumber(rose.timeFrom_s),
                CsvTable::formatNumber(rose.timeTo_s), CsvTable::formatNumber(rose.ringStep_deg),
                CsvTable::formatNumber(rose.meanTilt_deg), CsvTable::formatNumber(rose.maxTilt_deg),
                roseCell(rose.meanHeelDirection_deg), CsvTable::formatNumber(rose.meanLean_deg),
                roseDirectionCell(figure.waveDirection_deg), roseDirectionCell(figure.currentDirection_deg),
                roseDirectionCell(figure.windDirection_deg), roseCell(figure.lightDivergence_deg)});
  return table;
}

std::vector<LegendEntry> legendOf(const TiltRoseFigure& figure, const Rose& rose, const FigureStyle& style) {
  std::vector<LegendEntry> entries;
  if (rose.meanHeelDirection_deg) {
    entries.push_back(lineEntry("Mean heel direction " + degreesText(*rose.meanHeelDirection_deg), kRoseMeanSlot,
                                kRoseMeanWidth * style.lineWidth));
    entries.push_back(symbolEntry("The samples' centroid, " + tiltDegreesText(rose.meanLean_deg) + " out",
                                  kRoseMeanSlot, marker::kCircle));
  }
  if (figure.lightDivergence_deg) {
    entries.push_back(lineEntry("Light's vertical divergence " + tiltDegreesText(*figure.lightDivergence_deg),
                                kRoseDivergenceSlot, kRoseMeanWidth * style.lineWidth, line_style::kLongDash));
  }
  if (figure.waveDirection_deg) {
    entries.push_back(lineEntry("Waves → " + degreesText(*figure.waveDirection_deg),
                                palette::familySlot(kCompassWaveColour), style.lineWidth));
  }
  if (figure.currentDirection_deg) {
    entries.push_back(lineEntry("Current → " + degreesText(*figure.currentDirection_deg) + " (surface)",
                                palette::familySlot(kCompassCurrentColour), style.lineWidth));
  }
  if (figure.windDirection_deg) {
    entries.push_back(lineEntry("Wind → " + degreesText(*figure.windDirection_deg),
                                palette::familySlot(kCompassWindColour), style.lineWidth));
  }
  entries.push_back(noteEntry("Radius: the tilt (°)"));
  entries.push_back(noteEntry("Angle: where the axis leans to"));
  return entries;
}

std::string titleOf(const TiltRoseFigure& figure) {
  const std::string of = figure.sceneName.empty() ? "" : " of " + figure.sceneName;
  return "Tilt rose" + of + ", seen from above (north +X up, east +Y right)";
}

std::string subtitleOf(const Rose& rose) {
  std::string text = fmt::format("{} {}, t = {:.1f}-{:.1f} s", rose.sampleCount,
                                 rose.sampleCount == 1 ? "sample" : "samples", rose.timeFrom_s, rose.timeTo_s);
  if (rose.meanHeelDirection_deg) text += "   ·   mean heel direction " + degreesText(*rose.meanHeelDirection_deg);
  text += "   ·   tilt: mean " + tiltDegreesText(rose.meanTilt_deg) + ", max " + tiltDegreesText(rose.maxTilt_deg);
  text += "   ·   cells of " + formatTickLabel(kTiltRoseSector_deg, 0) + "° × " +
          formatTickLabel(rose.ringStep_deg, rose.ringDecimals) + "°";
  return text;
}

// The title and the numbers beneath it, as drawPlanHeading draws them, the numbers smaller where
// they would run off the page.
void drawRoseHeading(PlotStream& stream, const PlanHeading& heading, const std::string& title,
                     const std::string& subtitle) {
  const FigureStyle& style = stream.style();
  const double e = style.fontHeight_px;
  drawPageTitle(stream, title, heading.titleCentreY);
  const double natural_px = textWidth_em(subtitle) * e, room_px = style.width_px - e;
  if (natural_px > room_px) stream.setTextHeight(e * room_px / natural_px);
  stream.pls().ptex(0.5, heading.subtitleCentreY, 1.0, 0.0, 0.5, plotText(subtitle).c_str());
  stream.setTextHeight(e);
}

// The rose's square frame at the left; beside it the colour bar, and beside that the legend at
// the top and the compass at the bottom.
struct RoseLayout {
  PlanHeading heading;
  PageBox frame;              // square; the rose at its centre
  double extent_deg = 1.0;    // the window's half side, in degrees of tilt
  PageBox colourBarStrip;
  PageBox besideBar;          // a frame as high as the rose's, ending where the bar's strip ends
  std::optional<PageBox> compass;
};

bool hasArrows(const TiltRoseFigure& figure) {
  return figure.waveDirection_deg || figure.currentDirection_deg || figure.windDirection_deg;
}

RoseLayout layoutOf(const FigureStyle& style, const TiltRoseFigure& figure, const Rose& rose,
                    AxisRange shareRange_pct, double legend_px) {
  const double e = style.fontHeight_px;
  RoseLayout layout;
  layout.heading = planHeading(style);
  const double top_px = layout.heading.top_px, bottom_px = 0.8 * e, left_px = 0.8 * e;
  const double high_px = style.height_px - top_px - bottom_px;
  const double bar_px = colourBarWidth_px(style, shareRange_pct);
  // As wide as compassBox makes it beside a frame of the rose's height.
  const double compass_px = hasArrows(figure) ? kRoseCompassShare * high_px + 6.1 * e : 0.0;
  const double right_px = bar_px + std::max(legend_px, compass_px) + e;
  const double side_px = std::max(1.0, std::min(high_px, style.width_px - left_px - right_px));
  layout.frame = {left_px / style.width_px, (left_px + side_px) / style.width_px,
                  1.0 - (top_px + side_px) / style.height_px, 1.0 - top_px / style.height_px};
  // The outer ring, and room beyond it for the bearings' labels at this scale.
  layout.extent_deg = rose.outer_deg() / std::max(0.5, 1.0 - 2.0 * kRoseLabelRoom_em * e / side_px);
  const double barEnd = layout.frame.x1 + bar_px / style.width_px;
  layout.colourBarStrip = {layout.frame.x1, barEnd, layout.frame.y0, layout.frame.y1};
  layout.besideBar = {layout.frame.x0, barEnd, layout.frame.y0, layout.frame.y1};
  if (hasArrows(figure)) layout.compass = compassBox(style, layout.besideBar);
  return layout;
}

// A closed polyline in the rose's plane (east, north).
struct RosePath {
  std::vector<double> east, north;
  void add(double radius_deg, double bearing_deg) {
    east.push_back(radius_deg * std::sin(roseRadians(bearing_deg)));
    north.push_back(radius_deg * std::cos(roseRadians(bearing_deg)));
  }
};

RosePath ringPath(double radius_deg) {
  RosePath ring;
  for (int k = 0; k <= kRoseCircleSegments; ++k) ring.add(radius_deg, 360.0 * k / kRoseCircleSegments);
  return ring;
}

// The cells that hold samples, each in viridis by its share; a hairline of its own colour round
// each closes the seams anti-aliasing would leave between neighbours.
void drawCells(PlotStream& stream, const Rose& rose, AxisRange shareRange) {
  plstream& pls = stream.pls();
  stream.setLineWidth(1.0);
  for (int k = 0; k < kRoseSectors; ++k) {
    const double from_deg = (k - 0.5) * kTiltRoseSector_deg;
    for (int j = 0; j < rose.rings; ++j) {
      if (rose.at(k, j) == 0) continue;
      RosePath cell;
      for (int s = 0; s <= kRoseArcChords; ++s) {
        cell.add((j + 1) * rose.ringStep_deg, from_deg + kTiltRoseSector_deg * s / kRoseArcChords);
      }
      for (int s = kRoseArcChords; s >= 0; --s) {
        cell.add(j * rose.ringStep_deg, from_deg + kTiltRoseSector_deg * s / kRoseArcChords);
      }
      pls.col1(colourCoordinate(shareRange, 100.0 * rose.share(k, j)));
      pls.fill(static_cast<PLINT>(cell.east.size()), cell.east.data(), cell.north.data());
      cell.add((j + 1) * rose.ringStep_deg, from_deg);
      pls.line(static_cast<PLINT>(cell.east.size()), cell.east.data(), cell.north.data());
    }
  }
}

// Of the diagonal bearings (22.5, 67.5, ... deg), the one with the fewest samples near it: the
// ring labels go along it.
double ringLabelBearing(const Rose& rose) {
  double best_deg = 22.5;
  long long fewest = -1;
  for (int d = 0; d < 8; ++d) {
    const double bearing_deg = 22.5 + 45.0 * d;
    long long near = 0;
    for (double offset_deg : {-10.0, 0.0, 10.0}) near += rose.inSector(sectorOf(bearing_deg + offset_deg));
    if (fewest < 0 || near < fewest) {
      fewest = near;
      best_deg = bearing_deg;
    }
  }
  return best_deg;
}

// Every how many rings a label goes, so that neighbours along the bearing clear each other: one is
// shifted from the next across by the ring spacing times |sin b| and up by it times |cos b|, and
// clears it when either shift exceeds the labels' width or height.
int ringLabelStride(const Rose& rose, double bearing_rad, double em_px, double degreesPerPixel) {
  const double widest_em = textWidth_em(formatTickLabel(rose.outer_deg(), rose.ringDecimals) + "°") + 0.8;
  const double needed_px = std::min(widest_em * em_px / std::max(std::abs(std::sin(bearing_rad)), 1e-6),
                                    1.4 * em_px / std::max(std::abs(std::cos(bearing_rad)), 1e-6));
  const double spacing_px = rose.ringStep_deg / degreesPerPixel;
  return std::clamp(static_cast<int>(std::ceil(needed_px / spacing_px - 1e-9)), 1, rose.rings);
}

std::string bearingLabel(int bearing_deg) {
  const std::string degrees = std::to_string(bearing_deg) + "°";
  switch (bearing_deg) {
    case 0: return "N " + degrees;
    case 90: return "E " + degrees;
    case 180: return "S " + degrees;
    case 270: return "W " + degrees;
    default: return degrees;
  }
}

// Rings and spokes over the cells, the outer ring in ink, the bearings round it and the rings'
// tilts along the emptiest diagonal.
void drawGrid(PlotStream& stream, const Rose& rose, double degreesPerPixel) {
  plstream& pls = stream.pls();
  const FigureStyle& style = stream.style();
  const double e = style.fontHeight_px, outer_deg = rose.outer_deg();
  for (int j = 1; j < rose.rings; ++j) {
    const RosePath ring = ringPath(j * rose.ringStep_deg);
    drawPolyline(stream, ring.east, ring.north, colour_slot::kMuted, 1.0);
  }
  for (double bearing_deg = 0.0; bearing_deg < 360.0; bearing_deg += kRoseSpoke_deg) {
    RosePath spoke;
    spoke.add(0.0, bearing_deg);
    spoke.add(outer_deg, bearing_deg);
    drawPolyline(stream, spoke.east, spoke.north, colour_slot::kMuted, 1.0);
  }
  const RosePath rim = ringPath(outer_deg);
  drawPolyline(stream, rim.east, rim.north, colour_slot::kInk, style.axisLineWidth);

  pls.col0(colour_slot::kInk);
  for (int bearing_deg = 0; bearing_deg < 360; bearing_deg += static_cast<int>(kRoseSpoke_deg)) {
    const double b = roseRadians(bearing_deg);
    // Beyond the rim by the gap, and by half the text's height above and below it.
    const double radius_deg = outer_deg + (kRoseLabelGap_em + 0.5 * std::abs(std::cos(b))) * e * degreesPerPixel;
    const double just = std::sin(b) > 0.3 ? 0.0 : std::sin(b) < -0.3 ? 1.0 : 0.5;
    pls.ptex(radius_deg * std::sin(b), radius_deg * std::cos(b), 1.0, 0.0, just,
             plotText(bearingLabel(bearing_deg)).c_str());
  }
  const double labelBearing = roseRadians(ringLabelBearing(rose));
  const int stride = ringLabelStride(rose, labelBearing, e, degreesPerPixel);
  for (int j = stride; j <= rose.rings; j += stride) {
    const double radius_deg = j * rose.ringStep_deg;
    drawLabelOnCard(stream, radius_deg * std::sin(labelBearing), radius_deg * std::cos(labelBearing), 0.5,
                    formatTickLabel(radius_deg, rose.ringDecimals) + "°", degreesPerPixel, degreesPerPixel,
                    kRoseCardAlpha);
  }
}

void drawMeanAndDivergence(PlotStream& stream, const TiltRoseFigure& figure, const Rose& rose) {
  const FigureStyle& style = stream.style();
  if (figure.lightDivergence_deg && *figure.lightDivergence_deg > 0.0) {
    const RosePath ring = ringPath(*figure.lightDivergence_deg);
    drawPolyline(stream, ring.east, ring.north, kRoseDivergenceSlot, kRoseMeanWidth * style.lineWidth,
                 line_style::kLongDash);
  }
  if (rose.meanHeelDirection_deg) {
    RosePath mean;
    mean.add(0.0, *rose.meanHeelDirection_deg);
    mean.add(rose.outer_deg(), *rose.meanHeelDirection_deg);
    drawPolyline(stream, mean.east, mean.north, kRoseMeanSlot, kRoseMeanWidth * style.lineWidth);
    RosePath centroid;
    centroid.add(rose.meanLean_deg, *rose.meanHeelDirection_deg);
    drawMarkers(stream, centroid.east, centroid.north, marker::kCircle, kRoseMeanSlot, 1.0);
  }
}

void drawArrows(PlotStream& stream, const PageBox& box, const TiltRoseFigure& figure) {
  std::vector<CompassArrow> arrows;
  if (figure.waveDirection_deg) arrows.push_back({*figure.waveDirection_deg, kCompassWaveColour, kCompassWaveLength});
  if (figure.currentDirection_deg) {
    arrows.push_back({*figure.currentDirection_deg, kCompassCurrentColour, kCompassCurrentLength});
  }
  if (figure.windDirection_deg) arrows.push_back({*figure.windDirection_deg, kCompassWindColour, kCompassWindLength});
  drawCompass(stream, box, arrows,
              compassHeading(figure.waveDirection_deg.has_value(), figure.currentDirection_deg.has_value(),
                             figure.windDirection_deg.has_value()));
}

void draw(PlotStream& stream, const TiltRoseFigure& figure, const Rose& rose) {
  plstream& pls = stream.pls();
  const FigureStyle& style = stream.style();
  const AxisRange shareRange_pct{0.0, 100.0 * largestShare(rose)};
  const std::vector<LegendEntry> legend = legendOf(figure, rose, style);
  const RoseLayout layout = layoutOf(style, figure, rose, shareRange_pct, legendWidth_px(style, legend));
  const PageBox& frame = layout.frame;
  const double degreesPerPixel = 2.0 * layout.extent_deg / ((frame.x1 - frame.x0) * style.width_px);

  useViridisColourMap(stream);
  pls.vpor(frame.x0, frame.x1, frame.y0, frame.y1);
  pls.wind(-layout.extent_deg, layout.extent_deg, -layout.extent_deg, layout.extent_deg);
  drawCells(stream, rose, shareRange_pct);
  drawGrid(stream, rose, degreesPerPixel);
  drawMeanAndDivergence(stream, figure, rose);

  drawColourBar(stream, layout.colourBarStrip, shareRange_pct, "Samples in the cell (%)", kRoseColourBarHeight);
  drawLegend(stream, layout.besideBar, legend, LegendPlacement::OutsideRight);
  if (layout.compass) drawArrows(stream, *layout.compass, figure);
  drawRoseHeading(stream, layout.heading, titleOf(figure), subtitleOf(rose));
}

}  // namespace

FigureFiles writeTiltRoseFigure(const FigureOutput& output, const TiltRoseFigure& figure) {
  validate(figure);
  const Rose rose = roseOf(figure);
  const NamedTable tables[] = {{"", cellTable(rose)}, {"summary", summaryTable(figure, rose)}};
  return writeFigure(output, [&figure, &rose](PlotStream& stream) { draw(stream, figure, rose); }, tables);
}

}  // namespace buoysim
