#include "plot/tilt_figures.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/statistics.hpp"
#include "plot/plot_legend.hpp"
#include "plot/plot_primitives.hpp"
#include "plot/tilt_samples.hpp"

namespace buoysim {
namespace {

constexpr int kTiltSlot = colour_slot::kFamilyFirst;           // blue
constexpr int kFreeboardSlot = colour_slot::kFamilyFirst + 2;  // bluish green
constexpr int kMpmSlot = colour_slot::kFamilyFirst + 3;        // reddish purple
constexpr int kDivergenceSlot = colour_slot::kReference;       // vermillion
constexpr int kMeanSlot = colour_slot::kInk;  // over a dense trace of a long record, which hides a line of its colour
constexpr double kTraceWidth = 0.6;      // of the style's line width: dense traces
constexpr double kMarkLineWidth = 0.8;   // the MPM's and the divergence's lines
constexpr double kWaterLineWidth = 1.6;  // of the axis line width: the freeboard's 0, emphasised
constexpr double kAwashAlpha = 0.22;  // of the sea's blue, over the window's grey
constexpr double kTiltPanelShare = 0.64;  // of the page's height; the freeboard's panel has the rest
constexpr double kTiltHeadroom_em = 1.8;  // above the highest line: the maximum's mark and label
constexpr double kLabelCardAlpha = 0.8;   // the labels' white cards over the data
constexpr double kMarkerOffset_em = 0.55; // triangles just beyond the extremes, pointing at them
constexpr double kMarkerRoom_em = 1.2;    // below the lowest freeboard: its triangle

// The analysis window's statistics. WindowStatistics' fields are named for tension (mean_N,
// ...): here they hold degrees (tilt) and metres (freeboard).
struct TiltWindowStatistics {
  WindowStatistics tilt_deg;
  WindowStatistics freeboard_m;
  std::optional<double> shareAboveDivergence;  // of the window's samples
  double awashShare = 0.0;                     // of the window's samples
};

double windowEnd(const TiltTimeSeriesFigure& figure) { return std::min(figure.analysisEnd_s, figure.time_s.back()); }

TimeWindow windowOf(const TiltTimeSeriesFigure& figure) { return {figure.analysisStart_s, windowEnd(figure)}; }

void validate(const TiltTimeSeriesFigure& figure) {
  checkTiltSamples("tilt time series", 2, figure.time_s, figure.tilt_deg, {"freeboard", figure.freeboard_m},
                   figure.lightDivergence_deg);
  for (std::size_t i = 1; i < figure.time_s.size(); ++i) {
    if (!(figure.time_s[i] > figure.time_s[i - 1])) {
      throw std::invalid_argument("tilt time series: the times do not increase at sample " + std::to_string(i));
    }
  }
  if (!std::isfinite(figure.analysisStart_s) || std::isnan(figure.analysisEnd_s) ||
      !(figure.analysisStart_s < windowEnd(figure))) {
    throw std::invalid_argument("tilt time series: the analysis window is empty");
  }
  if (figure.mostProbableMaximumTilt_deg && !std::isfinite(*figure.mostProbableMaximumTilt_deg)) {
    throw std::invalid_argument("tilt time series: the most probable maximum is not finite");
  }
}

TiltWindowStatistics statisticsOf(const TiltTimeSeriesFigure& figure) {
  const TimeWindow window = windowOf(figure);
  TiltWindowStatistics st{windowStatistics(figure.time_s, figure.tilt_deg, window),
                          windowStatistics(figure.time_s, figure.freeboard_m, window), std::nullopt, 0.0};
  std::size_t above = 0, awash = 0;
  for (std::size_t i = 0; i < figure.time_s.size(); ++i) {
    if (!window.contains(figure.time_s[i])) continue;
    // The light shows at the horizon while the tilt is at most its divergence (core/body/spar_frame.hpp).
    if (figure.lightDivergence_deg && figure.tilt_deg[i] > *figure.lightDivergence_deg) ++above;
    if (figure.freeboard_m[i] < 0.0) ++awash;
  }
  const auto samples = static_cast<double>(st.tilt_deg.sampleCount);
  if (figure.lightDivergence_deg) st.shareAboveDivergence = static_cast<double>(above) / samples;
  st.awashShare = static_cast<double>(awash) / samples;
  return st;
}

std::string freeboardText(double value_m) { return fmt::format("{:.2f} m", value_m); }
std::string atTimeText(double time_s) { return fmt::format("t = {:.1f} s", time_s); }
// A share that rounds to 0.0 % but is not 0 is written "< 0.1 %".
std::string shareText(double share) {
  return share > 0.0 && share < 0.0005 ? "< 0.1 %" : fmt::format("{:.1f} %", 100.0 * share);
}

CsvTable dataTable(const TiltTimeSeriesFigure& figure) {
  CsvTable table({{"time_s", "s"}, {"tilt_deg", "deg"}, {"freeboard_m", "m"}});
  for (std::size_t i = 0; i < figure.time_s.size(); ++i) {
    const double row[] = {figure.time_s[i], figure.tilt_deg[i], figure.freeboard_m[i]};
    table.addNumericRow(row);
  }
  return table;
}

CsvTable statisticsTable(const TiltTimeSeriesFigure& figure, const TiltWindowStatistics& st) {
  CsvTable table({{"series", "-"}, {"statistic", "-"}, {"value", "-"}, {"unit", "-"}, {"time_s", "s"}});
  const auto row = [&table](const char* series, const char* statistic, double value, const char* unit,
                            double time_s = std::nan("")) {
    table.addRow({series, statistic, CsvTable::formatNumber(value), unit, CsvTable::formatNumber(time_s)});
  };
  row("tilt", "mean", st.tilt_deg.mean_N, "deg");
  row("tilt", "max", st.tilt_deg.max_N, "deg", st.tilt_deg.timeOfMax_s);
  row("tilt", "std", st.tilt_deg.std_N, "deg");
  if (figure.mostProbableMaximumTilt_deg) row("tilt", "mpm", *figure.mostProbableMaximumTilt_deg, "deg");
  if (figure.lightDivergence_deg) {
    row("tilt", "light_divergence", *figure.lightDivergence_deg, "deg");
    row("tilt", "share_above_divergence", *st.shareAboveDivergence, "-");
  }
  row("freeboard", "mean", st.freeboard_m.mean_N, "m");
  row("freeboard", "min", st.freeboard_m.min_N, "m", st.freeboard_m.timeOfMin_s);
  row("freeboard", "awash_share", st.awashShare, "-");
  table.addRow({"window", "analysis_window_s", "", "s",
                CsvTable::formatNumber(figure.analysisStart_s) + "-" + CsvTable::formatNumber(windowEnd(figure))});
  return table;
}

std::vector<LegendEntry> tiltLegendOf(const TiltTimeSeriesFigure& figure, const TiltWindowStatistics& st,
                                      const FigureStyle& style) {
  std::vector<LegendEntry> entries = {
      lineEntry("Tilt of the axis from the vertical", kTiltSlot, kTraceWidth * style.lineWidth),
      lineEntry("Mean " + tiltDegreesText(st.tilt_deg.mean_N), kMeanSlot, style.lineWidth, line_style::kLongDash),
      symbolEntry("Max " + tiltDegreesText(st.tilt_deg.max_N) + " at " + atTimeText(st.tilt_deg.timeOfMax_s), kTiltSlot,
                  marker::kDownTriangle)};
  if (figure.mostProbableMaximumTilt_deg) {
    entries.push_back(lineEntry("Most probable max. (MPM) " + tiltDegreesText(*figure.mostProbableMaximumTilt_deg),
                                kMpmSlot, kMarkLineWidth * style.lineWidth, line_style::kShortDash));
  }
  if (figure.lightDivergence_deg) {
    entries.push_back(lineEntry("Light's vertical divergence " + tiltDegreesText(*figure.lightDivergence_deg),
                                kDivergenceSlot, kMarkLineWidth * style.lineWidth));
    // Said here rather than on the line: a storm's trace crosses it every few seconds and
    // leaves no room there for a label.
    entries.push_back(noteEntry("Tilt above it " + shareText(*st.shareAboveDivergence) + " of the window"));
  }
  entries.push_back(boxEntry("Analysis window", colour_slot::kWindow));
  return entries;
}

// The awash entry's box is the scratch colour, set to the band's translucent blue before the
// legend is drawn.
std::vector<LegendEntry> freeboardLegendOf(const TiltWindowStatistics& st, const FigureStyle& style) {
  return {lineEntry("Freeboard of the deck", kFreeboardSlot, kTraceWidth * style.lineWidth),
          symbolEntry("Min " + freeboardText(st.freeboard_m.min_N) + " at " + atTimeText(st.freeboard_m.timeOfMin_s),
                      kFreeboardSlot, marker::kUpTriangle),
          lineEntry("The water's level (freeboard 0)", colour_slot::kInk, kWaterLineWidth * style.axisLineWidth),
          boxEntry("Awash (freeboard < 0): " + shareText(st.awashShare) + " of the window", colour_slot::kScratch)};
}

std::string titleOf(const TiltTimeSeriesFigure& figure) {
  return "Tilt and deck freeboard of the spar" + (figure.sceneName.empty() ? "" : ", " + figure.sceneName);
}

double framePixelsHigh(const FigureStyle& style, const AxesSpec& spec) {
  return (spec.frame.y1 - spec.frame.y0) * style.height_px;
}

// Data units of spec's y axis in one pixel, and of its x axis.
double yPerPixel(const FigureStyle& style, const AxesSpec& spec) {
  return spec.y.span() / framePixelsHigh(style, spec);
}
double xPerPixel(const FigureStyle& style, const AxesSpec& spec) {
  return spec.x.span() / ((spec.frame.x1 - spec.frame.x0) * style.width_px);
}

struct TiltLayout {
  AxesSpec tilt;
  AxesSpec freeboard;
};

// The tilt's panel above the freeboard's, one time axis: frames of one width, left edges aligned,
// the legends beside them.
TiltLayout layoutOf(const FigureStyle& style, const TiltTimeSeriesFigure& figure, double legend_px) {
  const double e = style.fontHeight_px;
  TiltLayout layout;
  AxesSpec& tilt = layout.tilt;
  tilt.title = titleOf(figure);
  tilt.yLabel = "Tilt (°)";
  tilt.x = {figure.time_s.front(), figure.time_s.back()};
  double top_deg = *std::max_element(figure.tilt_deg.begin(), figure.tilt_deg.end());
  if (figure.mostProbableMaximumTilt_deg) top_deg = std::max(top_deg, *figure.mostProbableMaximumTilt_deg);
  if (figure.lightDivergence_deg) top_deg = std::max(top_deg, *figure.lightDivergence_deg);
  top_deg = std::max(top_deg, 0.5);  // an upright spar still gets an axis
  tilt.y = {0.0, top_deg};

  AxesSpec& freeboard = layout.freeboard;
  freeboard.xLabel = "Time t (s)";
  freeboard.yLabel = "Freeboard (m)";
  freeboard.x = tilt.x;
  freeboard.y = padded(includeValue(rangeOf({figure.freeboard_m}), 0.0), 0.06);
  freeboard.targetTicksY = 4;

  const AxesMargins tiltMargins = axesMargins(style, tilt), freeboardMargins = axesMargins(style, freeboard);
  const double left_px = std::max(tiltMargins.left_px, freeboardMargins.left_px);
  const double right_px = tiltMargins.right_px + legend_px;
  const double split = 1.0 - kTiltPanelShare;
  // Below the tilt's frame only its tick labels: the time axis is labelled once, at the bottom.
  tilt.frame = insetBox(style, {0.0, 1.0, split, 1.0}, left_px, right_px, 2.5 * e, tiltMargins.top_px);
  freeboard.frame = insetBox(style, {0.0, 1.0, 0.0, split}, left_px, right_px, freeboardMargins.bottom_px, 0.9 * e);
  // Room above the highest line for the maximum's mark and its label, and below the freeboard's
  // trace for the minimum's mark.
  const double tilt_px = framePixelsHigh(style, tilt);
  tilt.y.max = top_deg * tilt_px / (tilt_px - kTiltHeadroom_em * e);
  const double freeboard_px = framePixelsHigh(style, freeboard);
  freeboard.y.min -= kMarkerRoom_em * e * freeboard.y.span() / (freeboard_px - kMarkerRoom_em * e);
  return layout;
}

// text at (x, y) of spec's window on a card (drawLabelOnCard).
void drawCardLabel(PlotStream& stream, const AxesSpec& spec, double x, double y, double just, const std::string& text) {
  drawLabelOnCard(stream, x, y, just, text, xPerPixel(stream.style(), spec), yPerPixel(stream.style(), spec),
                  kLabelCardAlpha);
}

void drawTiltPanel(PlotStream& stream, const TiltTimeSeriesFigure& figure, const TiltWindowStatistics& st,
                   const AxesSpec& spec) {
  const FigureStyle& style = stream.style();
  const double e = style.fontHeight_px;
  const double start_s = figure.analysisStart_s, end_s = windowEnd(figure);
  beginAxes(stream, spec);
  fillRectangle(stream, start_s, end_s, spec.y.low(), spec.y.high(), colour_slot::kWindow);
  beginAxes(stream, spec);  // grid again, over the shading
  drawPolyline(stream, figure.time_s, figure.tilt_deg, kTiltSlot, kTraceWidth * style.lineWidth);
  drawSegment(stream, start_s, st.tilt_deg.mean_N, end_s, st.tilt_deg.mean_N, kMeanSlot, style.lineWidth,
              line_style::kLongDash);
  if (figure.mostProbableMaximumTilt_deg) {
    const double mpm_deg = *figure.mostProbableMaximumTilt_deg;
    drawSegment(stream, start_s, mpm_deg, end_s, mpm_deg, kMpmSlot, kMarkLineWidth * style.lineWidth,
                line_style::kShortDash);
  }
  if (figure.lightDivergence_deg) {
    const double divergence_deg = *figure.lightDivergence_deg;
    drawSegment(stream, spec.x.low(), divergence_deg, spec.x.high(), divergence_deg, kDivergenceSlot,
                kMarkLineWidth * style.lineWidth);
  }
  const double maxTime_s = st.tilt_deg.timeOfMax_s;
  const double markY = st.tilt_deg.max_N + kMarkerOffset_em * e * yPerPixel(style, spec);
  const double maxX[] = {maxTime_s}, maxY[] = {markY};
  drawMarkers(stream, maxX, maxY, marker::kDownTriangle, kTiltSlot, 1.0);
  // The label on the side of the mark with more room.
  const bool leftHalf = maxTime_s - spec.x.low() < 0.6 * spec.x.span();
  const double gap = 0.8 * e * xPerPixel(style, spec);
  drawCardLabel(stream, spec, leftHalf ? maxTime_s + gap : maxTime_s - gap, markY, leftHalf ? 0.0 : 1.0,
                "max " + tiltDegreesText(st.tilt_deg.max_N) + " at " + atTimeText(maxTime_s));
  finishAxes(stream, spec);
}

void drawFreeboardPanel(PlotStream& stream, const TiltTimeSeriesFigure& figure, const TiltWindowStatistics& st,
                        const AxesSpec& spec) {
  const FigureStyle& style = stream.style();
  beginAxes(stream, spec);
  fillRectangle(stream, figure.analysisStart_s, windowEnd(figure), spec.y.low(), spec.y.high(), colour_slot::kWindow);
  // Awash below the water's level: a spell there lasts a fraction of a wave period, too short to
  // see as a patch under the trace, so the band is shaded and the trace dips into it.
  const double awashX[] = {spec.x.low(), spec.x.high(), spec.x.high(), spec.x.low()};
  const double awashY[] = {spec.y.low(), spec.y.low(), 0.0, 0.0};
  fillPolygon(stream, awashX, awashY, palette::kSea, kAwashAlpha);
  beginAxes(stream, spec);
  drawSegment(stream, spec.x.low(), 0.0, spec.x.high(), 0.0, colour_slot::kInk, kWaterLineWidth * style.axisLineWidth);
  drawPolyline(stream, figure.time_s, figure.freeboard_m, kFreeboardSlot, kTraceWidth * style.lineWidth);
  const double minX[] = {st.freeboard_m.timeOfMin_s};
  const double minY[] = {st.freeboard_m.min_N - kMarkerOffset_em * style.fontHeight_px * yPerPixel(style, spec)};
  drawMarkers(stream, minX, minY, marker::kUpTriangle, kFreeboardSlot, 1.0);
  finishAxes(stream, spec);
}

void draw(PlotStream& stream, const TiltTimeSeriesFigure& figure, const TiltWindowStatistics& st) {
  const FigureStyle& style = stream.style();
  const std::vector<LegendEntry> tiltLegend = tiltLegendOf(figure, st, style);
  const std::vector<LegendEntry> freeboardLegend = freeboardLegendOf(st, style);
  const TiltLayout layout =
      layoutOf(style, figure, std::max(legendWidth_px(style, tiltLegend), legendWidth_px(style, freeboardLegend)));
  drawTiltPanel(stream, figure, st, layout.tilt);
  drawLegend(stream, layout.tilt.frame, tiltLegend, LegendPlacement::OutsideRight);
  drawFreeboardPanel(stream, figure, st, layout.freeboard);
  stream.useScratchColour(palette::kSea, kAwashAlpha);
  drawLegend(stream, layout.freeboard.frame, freeboardLegend, LegendPlacement::OutsideRight);
}

}  // namespace

FigureFiles writeTiltTimeSeriesFigure(const FigureOutput& output, const TiltTimeSeriesFigure& figure) {
  validate(figure);
  const TiltWindowStatistics st = statisticsOf(figure);
  const NamedTable tables[] = {{"", dataTable(figure)}, {"stats", statisticsTable(figure, st)}};
  return writeFigure(output, [&figure, &st](PlotStream& stream) { draw(stream, figure, st); }, tables);
}

}  // namespace buoysim
