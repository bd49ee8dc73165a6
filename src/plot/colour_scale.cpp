#include "plot/colour_scale.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>

#include "colour/viridis.hpp"
#include "plot/figure_style.hpp"

namespace buoysim {
namespace {

constexpr int kColourMapStops = 17;
constexpr double kBarWidth_em = 1.3;

}  // namespace

void useViridisColourMap(PlotStream& stream) {
  std::array<PLFLT, kColourMapStops> position{}, r{}, g{}, b{};
  for (int i = 0; i < kColourMapStops; ++i) {
    const double t = static_cast<double>(i) / (kColourMapStops - 1);
    const Rgb255 c = viridisRgb255(t);
    position[static_cast<std::size_t>(i)] = t;
    r[static_cast<std::size_t>(i)] = c[0] / 255.0;
    g[static_cast<std::size_t>(i)] = c[1] / 255.0;
    b[static_cast<std::size_t>(i)] = c[2] / 255.0;
  }
  stream.pls().scmap1n(256);
  stream.pls().scmap1l(true, kColourMapStops, position.data(), r.data(), g.data(), b.data(),
                       nullptr);
}

double colourCoordinate(AxisRange range, double value) {
  const double span = range.max - range.min;
  if (span == 0.0) return 0.5;
  return std::clamp((value - range.min) / span, 0.0, 1.0);
}

void drawColouredSegments(PlotStream& stream, std::span<const double> x, std::span<const double> y,
                          std::span<const double> segmentValues, AxisRange range, double width_px) {
  const std::size_t points = std::min(x.size(), y.size());
  const std::size_t segments = points < 2 ? 0 : std::min(segmentValues.size(), points - 1);
  stream.setLineWidth(width_px);
  for (std::size_t k = 0; k < segments; ++k) {
    stream.pls().col1(colourCoordinate(range, segmentValues[k]));
    stream.pls().join(x[k], y[k], x[k + 1], y[k + 1]);
  }
}

double colourBarWidth_px(const FigureStyle& style, AxisRange range) {
  return style.fontHeight_px * (1.0 + kBarWidth_em + 0.6 + tickLabelWidth_em(range, 6) + 2.2);
}

void drawColourBar(PlotStream& stream, const PageBox& strip, AxisRange requestedRange,
                   std::string_view label, double heightFraction, ColourBarDirection direction) {
  const AxisRange range = drawableRange(requestedRange);
  plstream& pls = stream.pls();
  const FigureStyle& style = stream.style();
  pls.vpor(strip.x0, strip.x1, strip.y0, strip.y1);
  pls.col0(colour_slot::kInk);
  stream.setLineWidth(style.axisLineWidth);
  const double stripWidth_px = (strip.x1 - strip.x0) * style.width_px;

  const TickSpacing ticks = chooseTicks(range.span(), 6);
  PLINT labelOptions[] = {PL_COLORBAR_LABEL_RIGHT};
  const std::string text = plotText(label);
  const char* labels[] = {text.c_str()};
  const char* axisOptions[] = {"bcvtmo"};
  PLFLT tickSteps[] = {ticks.step};
  PLINT subTicks[] = {ticks.minorPerMajor};
  PLINT valueCounts[] = {2};
  const PLFLT values[] = {range.low(), range.high()};
  const PLFLT* valueArrays[] = {values};

  TickLabelFormat format{ticks.decimals, ticks.decimals};
  pls.slabelfunc(writeTickLabel, &format);
  PLFLT width = 0.0;
  PLFLT height = 0.0;
  const PLINT orientation = direction == ColourBarDirection::IncreasingDownward
                                ? PL_COLORBAR_ORIENT_BOTTOM
                                : PL_COLORBAR_ORIENT_TOP;
  pls.colorbar(&width, &height, PL_COLORBAR_GRADIENT | orientation,
               PL_POSITION_VIEWPORT | PL_POSITION_INSIDE | PL_POSITION_LEFT | PL_POSITION_TOP,
               style.fontHeight_px / stripWidth_px, 0.0, kBarWidth_em * style.fontHeight_px / stripWidth_px,
               heightFraction, colour_slot::kBackground, colour_slot::kInk, 1, 0.0, 0.0,
               colour_slot::kInk, 0.0, 1, labelOptions, labels, 1, axisOptions, tickSteps,
               subTicks, valueCounts, valueArrays);
  pls.slabelfunc(nullptr, nullptr);
}

}  // namespace buoysim
