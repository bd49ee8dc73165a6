#include "plot/range_figure.hpp"

#include <stdexcept>

#include "plot/plot_legend.hpp"
#include "plot/plot_primitives.hpp"
#include "plot/units.hpp"

namespace buoysim {
namespace {

constexpr int kRangeSlot = colour_slot::kFamilyFirst;  // blue

struct RangeData {
  std::vector<double> min_kN, mean_kN, max_kN;
};

std::vector<double> toKilonewtons(const std::vector<double>& values_N) {
  std::vector<double> kN;
  for (double v : values_N) kN.push_back(kilonewtonsFromNewtons(v));
  return kN;
}

RangeData dataOf(const TensionRangeFigure& figure) {
  return {toKilonewtons(figure.minTension_N), toKilonewtons(figure.meanTension_N),
          toKilonewtons(figure.maxTension_N)};
}

void validate(const TensionRangeFigure& figure) {
  const std::size_t n = figure.arcLength_m.size();
  if (n < 2 || figure.minTension_N.size() != n || figure.meanTension_N.size() != n ||
      figure.maxTension_N.size() != n) {
    throw std::invalid_argument("range graph: need >= 2 arc lengths and one min/mean/max each");
  }
}

CsvTable tableOf(const TensionRangeFigure& figure, const RangeData& data) {
  CsvTable table({{"arc_length_m", "m"},
                  {"min_tension_kN", "kN"},
                  {"mean_tension_kN", "kN"},
                  {"max_tension_kN", "kN"}});
  for (std::size_t i = 0; i < figure.arcLength_m.size(); ++i) {
    const double row[] = {figure.arcLength_m[i], data.min_kN[i], data.mean_kN[i], data.max_kN[i]};
    table.addNumericRow(row);
  }
  return table;
}

void draw(PlotStream& stream, const TensionRangeFigure& figure) {
  const FigureStyle& style = stream.style();
  const RangeData data = dataOf(figure);
  std::vector<LegendEntry> legend = {
      lineEntry("Maximum", kRangeSlot, 0.6 * style.lineWidth, line_style::kLongDash),
      lineEntry("Mean", kRangeSlot, style.lineWidth),
      lineEntry("Minimum", kRangeSlot, 0.6 * style.lineWidth, line_style::kLongDash),
      boxEntry("Range over the window", colour_slot::kBand)};
  if (!figure.clumpArcLength_m.empty()) {
    legend.push_back(lineEntry(figure.clumpLabel, colour_slot::kInk, 1.5, line_style::kShortDash));
  }

  AxesSpec spec;
  spec.title = figure.title;
  spec.xLabel = "Arc length from the buoy s (m)";
  spec.yLabel = "Effective tension (kN)";
  spec.x = includeValue(rangeOf({figure.arcLength_m}), 0.0);
  // From zero, so the eye reads the size of the range against the tension itself.
  spec.y = includeValue(rangeOf({data.min_kN, data.max_kN}), 0.0);
  spec.y.max += 0.06 * spec.y.span();
  const AxesMargins margins = axesMargins(style, spec);
  spec.frame = insetBox(style, {}, margins.left_px, margins.right_px + legendWidth_px(style, legend),
                        margins.bottom_px, margins.top_px);

  beginAxes(stream, spec);
  fillBetween(stream, figure.arcLength_m, data.min_kN, data.max_kN, palette::kBand, 1.0);
  beginAxes(stream, spec);  // grid over the band
  for (double s : figure.clumpArcLength_m) {
    drawSegment(stream, s, spec.y.low(), s, spec.y.high(), colour_slot::kInk, 1.5,
                line_style::kShortDash);
  }
  drawPolyline(stream, figure.arcLength_m, data.max_kN, kRangeSlot, 0.6 * style.lineWidth,
               line_style::kLongDash);
  drawPolyline(stream, figure.arcLength_m, data.min_kN, kRangeSlot, 0.6 * style.lineWidth,
               line_style::kLongDash);
  drawPolyline(stream, figure.arcLength_m, data.mean_kN, kRangeSlot, style.lineWidth);
  finishAxes(stream, spec);
  drawLegend(stream, spec.frame, legend, LegendPlacement::OutsideRight);
}

}  // namespace

FigureFiles writeTensionRangeFigure(const FigureOutput& output, const TensionRangeFigure& figure) {
  validate(figure);
  const NamedTable tables[] = {{"", tableOf(figure, dataOf(figure))}};
  return writeFigure(output, [&figure](PlotStream& stream) { draw(stream, figure); }, tables);
}

}  // namespace buoysim
