#include "plot/timeseries_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "plot/plot_legend.hpp"
#include "plot/plot_primitives.hpp"
#include "plot/units.hpp"

namespace buoysim {
namespace {

constexpr int kTopSlot = colour_slot::kFamilyFirst;       // blue
constexpr int kAnchorSlot = colour_slot::kFamilyFirst + 1;  // orange
constexpr double kSeriesWidth = 0.6;  // relative to the style's line width: dense traces

struct Series {
  std::string name;       // for the statistics table
  std::string label;      // for the legend
  int colourSlot;
  std::vector<double> kN;
  WindowStatistics statistics;
};

std::string kNText(double value_N) {
  char text[32];
  std::snprintf(text, sizeof text, "%#.3g kN", kilonewtonsFromNewtons(value_N));
  return text;
}

std::vector<double> toKilonewtons(const std::vector<double>& values_N) {
  std::vector<double> kN;
  kN.reserve(values_N.size());
  for (double v : values_N) kN.push_back(kilonewtonsFromNewtons(v));
  return kN;
}

double windowEnd(const TensionTimeSeriesFigure& figure) {
  return std::min(figure.analysisEnd_s, figure.time_s.back());
}

std::vector<Series> seriesOf(const TensionTimeSeriesFigure& figure) {
  std::vector<Series> series;
  const TimeWindow window{figure.analysisStart_s, windowEnd(figure)};
  series.push_back({figure.topName, "Tension at the " + figure.topName, kTopSlot, toKilonewtons(figure.topTension_N),
                    windowStatistics(figure.time_s, figure.topTension_N, window)});
  if (!figure.anchorTension_N.empty()) {
    series.push_back({"anchor", "Tension at the anchor", kAnchorSlot,
                      toKilonewtons(figure.anchorTension_N),
                      windowStatistics(figure.time_s, figure.anchorTension_N, window)});
  }
  return series;
}

void validate(const TensionTimeSeriesFigure& figure) {
  if (figure.time_s.size() < 2 || figure.topTension_N.size() != figure.time_s.size()) {
    throw std::invalid_argument("tension time series: need >= 2 times and one tension per time");
  }
  if (!figure.anchorTension_N.empty() && figure.anchorTension_N.size() != figure.time_s.size()) {
    throw std::invalid_argument("tension time series: anchor tension needs one value per time");
  }
  if (!(figure.analysisStart_s < windowEnd(figure))) {
    throw std::invalid_argument("tension time series: analysis window is empty");
  }
}

CsvTable dataTable(const TensionTimeSeriesFigure& figure, const std::vector<Series>& series) {
  CsvTable table({{"time_s", "s"}, {"top_tension_kN", "kN"}, {"anchor_tension_kN", "kN"}});
  for (std::size_t i = 0; i < figure.time_s.size(); ++i) {
    table.addRow({CsvTable::formatNumber(figure.time_s[i]), CsvTable::formatNumber(series[0].kN[i]),
                  series.size() > 1 ? CsvTable::formatNumber(series[1].kN[i]) : std::string()});
  }
  return table;
}

CsvTable statisticsTable(const TensionTimeSeriesFigure& figure, const std::vector<Series>& series) {
  CsvTable table({{"series", "-"}, {"statistic", "-"}, {"value_kN", "kN"}, {"time_s", "s"}});
  const std::string window = CsvTable::formatNumber(figure.analysisStart_s) + "-" +
                             CsvTable::formatNumber(windowEnd(figure));
  for (const Series& s : series) {
    const WindowStatistics& st = s.statistics;
    table.addRow({s.name, "mean", CsvTable::formatNumber(kilonewtonsFromNewtons(st.mean_N)), ""});
    table.addRow({s.name, "max", CsvTable::formatNumber(kilonewtonsFromNewtons(st.max_N)),
                  CsvTable::formatNumber(st.timeOfMax_s)});
    table.addRow({s.name, "min", CsvTable::formatNumber(kilonewtonsFromNewtons(st.min_N)),
                  CsvTable::formatNumber(st.timeOfMin_s)});
    table.addRow({s.name, "std", CsvTable::formatNumber(kilonewtonsFromNewtons(st.std_N)), ""});
  }
  table.addRow({"window", "analysis_window_s", "", window});
  return table;
}

std::vector<LegendEntry> legendOf(const std::vector<Series>& series, const FigureStyle& style) {
  std::vector<LegendEntry> entries;
  for (const Series& s : series) {
    entries.push_back(lineEntry(s.label, s.colourSlot, kSeriesWidth * style.lineWidth));
  }
  for (const Series& s : series) {
    const std::string where = " (" + s.name + ")";
    entries.push_back(lineEntry("Mean " + kNText(s.statistics.mean_N) + where, s.colourSlot,
                                style.lineWidth, line_style::kLongDash));
    entries.push_back(symbolEntry("Max " + kNText(s.statistics.max_N) + where, s.colourSlot,
                                  marker::kDownTriangle));
    entries.push_back(symbolEntry("Min " + kNText(s.statistics.min_N) + where, s.colourSlot,
                                  marker::kUpTriangle));
  }
  entries.push_back(boxEntry("Analysis window", colour_slot::kWindow));
  return entries;
}

void draw(PlotStream& stream, const TensionTimeSeriesFigure& figure) {
  const FigureStyle& style = stream.style();
  const std::vector<Series> series = seriesOf(figure);
  const std::vector<LegendEntry> legend = legendOf(series, style);

  AxesSpec spec;
  spec.title = figure.title;
  spec.xLabel = "Time t (s)";
  spec.yLabel = "Tension (kN)";
  spec.x = {figure.time_s.front(), figure.time_s.back()};
  std::vector<std::span<const double>> values;
  for (const Series& s : series) values.push_back(s.kN);
  spec.y = padded(rangeOfAll(values), 0.08);
  const AxesMargins margins = axesMargins(style, spec);
  spec.frame = insetBox(style, {}, margins.left_px, margins.right_px + legendWidth_px(style, legend),
                        margins.bottom_px, margins.top_px);

  beginAxes(stream, spec);
  const double end = windowEnd(figure);
  fillRectangle(stream, figure.analysisStart_s, end, spec.y.low(), spec.y.high(), colour_slot::kWindow);
  beginAxes(stream, spec);  // grid again, over the shading
  for (const Series& s : series) {
    drawPolyline(stream, figure.time_s, s.kN, s.colourSlot, kSeriesWidth * style.lineWidth);
  }
  for (const Series& s : series) {
    const WindowStatistics& st = s.statistics;
    drawSegment(stream, figure.analysisStart_s, kilonewtonsFromNewtons(st.mean_N), end,
                kilonewtonsFromNewtons(st.mean_N), s.colourSlot, style.lineWidth,
                line_style::kLongDash);
    const double maxX[] = {st.timeOfMax_s};
    const double minX[] = {st.timeOfMin_s};
    // Triangles just beyond the extremes, pointing at them.
    const double offset_kN =
        0.55 * style.fontHeight_px * spec.y.span() / ((spec.frame.y1 - spec.frame.y0) * style.height_px);
    const double maxY[] = {kilonewtonsFromNewtons(st.max_N) + offset_kN};
    const double minY[] = {kilonewtonsFromNewtons(st.min_N) - offset_kN};
    drawMarkers(stream, maxX, maxY, marker::kDownTriangle, s.colourSlot, 1.0);
    drawMarkers(stream, minX, minY, marker::kUpTriangle, s.colourSlot, 1.0);
  }
  finishAxes(stream, spec);
  drawLegend(stream, spec.frame, legend, LegendPlacement::OutsideRight);
}

}  // namespace

FigureFiles writeTensionTimeSeriesFigure(const FigureOutput& output,
                                         const TensionTimeSeriesFigure& figure) {
  validate(figure);
  const std::vector<Series> series = seriesOf(figure);
  const NamedTable tables[] = {{"", dataTable(figure, series)},
                               {"stats", statisticsTable(figure, series)}};
  return writeFigure(output, [&figure](PlotStream& stream) { draw(stream, figure); }, tables);
}

}  // namespace buoysim
