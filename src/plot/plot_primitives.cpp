#include "plot/plot_primitives.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "plot/plot_axes.hpp"

namespace buoysim {
namespace {

PLINT countOf(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size()) {
    throw std::invalid_argument("plot: x and y have different lengths (" +
                                std::to_string(x.size()) + ", " + std::to_string(y.size()) + ")");
  }
  return static_cast<PLINT>(x.size());
}

}  // namespace

void drawPolyline(PlotStream& stream, std::span<const double> x, std::span<const double> y,
                  int colourSlot, double width_px, int lineStyle) {
  const PLINT n = countOf(x, y);
  if (n < 2) return;
  plstream& pls = stream.pls();
  pls.col0(colourSlot);
  stream.setLineWidth(width_px);
  pls.lsty(lineStyle);
  pls.line(n, x.data(), y.data());
  pls.lsty(line_style::kSolid);
}

void drawMarkers(PlotStream& stream, std::span<const double> x, std::span<const double> y,
                 const char* glyph, int colourSlot, double scale) {
  const PLINT n = countOf(x, y);
  if (n < 1) return;
  plstream& pls = stream.pls();
  pls.col0(colourSlot);
  stream.setTextHeight(stream.style().fontHeight_px * scale);
  pls.string(n, x.data(), y.data(), glyph);
  stream.setTextHeight(stream.style().fontHeight_px);
}

void fillPolygon(PlotStream& stream, std::span<const double> x, std::span<const double> y,
                 const Rgb& colour, double alpha) {
  const PLINT n = countOf(x, y);
  if (n < 3) return;
  stream.useScratchColour(colour, alpha);
  stream.pls().fill(n, x.data(), y.data());
}

void fillBetween(PlotStream& stream, std::span<const double> x, std::span<const double> yLow,
                 std::span<const double> yHigh, const Rgb& colour, double alpha) {
  countOf(x, yLow);
  countOf(x, yHigh);
  std::vector<double> px(x.begin(), x.end());
  std::vector<double> py(yLow.begin(), yLow.end());
  px.insert(px.end(), x.rbegin(), x.rend());
  py.insert(py.end(), yHigh.rbegin(), yHigh.rend());
  fillPolygon(stream, px, py, colour, alpha);
}

void fillRectangle(PlotStream& stream, double x0, double x1, double y0, double y1,
                   int colourSlot) {
  const double px[4] = {x0, x1, x1, x0};
  const double py[4] = {y0, y0, y1, y1};
  stream.pls().col0(colourSlot);
  stream.pls().fill(4, px, py);
}

void drawSegment(PlotStream& stream, double x0, double y0, double x1, double y1, int colourSlot,
                 double width_px, int lineStyle) {
  const double px[2] = {x0, x1};
  const double py[2] = {y0, y1};
  drawPolyline(stream, px, py, colourSlot, width_px, lineStyle);
}

void drawLabelOnCard(PlotStream& stream, double x, double y, double just, std::string_view text,
                     double xPerPixel, double yPerPixel, double cardAlpha) {
  const double e = stream.style().fontHeight_px;
  const double margin = 0.3 * e * xPerPixel;  // of the card beyond the text, at each end
  const double width = textWidth_em(text) * e * xPerPixel + 2.0 * margin;
  const double halfHeight = 0.65 * e * yPerPixel;
  const double x0 = x - just * (width - 2.0 * margin) - margin;
  const double cardX[] = {x0, x0 + width, x0 + width, x0};
  const double cardY[] = {y - halfHeight, y - halfHeight, y + halfHeight, y + halfHeight};
  fillPolygon(stream, cardX, cardY, palette::kBackground, cardAlpha);
  stream.pls().col0(colour_slot::kInk);
  stream.pls().ptex(x, y, 1.0, 0.0, just, plotText(text).c_str());
}

}  // namespace buoysim
