// Drawing data in the current axes: polylines, markers, translucent fills.
// Requires plplotMutex() held and the axes' window set (beginAxes).
#pragma once

#include <span>
#include <string_view>

#include "plot/plot_stream.hpp"

namespace buoysim {

// PLplot's predefined line styles used by the figures (same numbers in legends).
namespace line_style {
inline constexpr int kSolid = 1;
inline constexpr int kShortDash = 2;
inline constexpr int kLongDash = 3;
}  // namespace line_style

void drawPolyline(PlotStream& stream, std::span<const double> x, std::span<const double> y,
                  int colourSlot, double width_px, int lineStyle = line_style::kSolid);
// One glyph (see marker:: in plot_legend.hpp) centred on each point.
void drawMarkers(PlotStream& stream, std::span<const double> x, std::span<const double> y,
                 const char* glyph, int colourSlot, double scale = 1.0);
void fillPolygon(PlotStream& stream, std::span<const double> x, std::span<const double> y,
                 const Rgb& colour, double alpha);
// The band between yLow(x) and yHigh(x).
void fillBetween(PlotStream& stream, std::span<const double> x, std::span<const double> yLow,
                 std::span<const double> yHigh, const Rgb& colour, double alpha);
void fillRectangle(PlotStream& stream, double x0, double x1, double y0, double y1,
                   int colourSlot);
void drawSegment(PlotStream& stream, double x0, double y0, double x1, double y1, int colourSlot,
                 double width_px, int lineStyle = line_style::kSolid);
// text in ink with its reference point at (x, y): at its middle height and at its left (just 0),
// centre (0.5) or right (1), on a white card of opacity cardAlpha that keeps it legible over the
// data beneath; xPerPixel and yPerPixel are the window's units in one pixel of the page.
void drawLabelOnCard(PlotStream& stream, double x, double y, double just, std::string_view text,
                     double xPerPixel, double yPerPixel, double cardAlpha = 0.8);

}  // namespace buoysim
