// Axes in the house style: a frame in page coordinates, a data window, a light grid
// beneath the data, ticks at 1-2-5 steps with labels whose decimals follow the step, axis
// labels with units, an optional title and an optional second y axis on the right.
// Every function here requires plplotMutex() held (see plot_stream.hpp).
#pragma once

#include <initializer_list>
#include <span>
#include <string>
#include <string_view>

#include "plot/plot_stream.hpp"

namespace buoysim {

// An axis from min to max. min > max is allowed: the axis then runs downward (depth)
// or leftward.
struct AxisRange {
  double min = 0.0;
  double max = 1.0;
  double low() const { return min < max ? min : max; }
  double high() const { return min < max ? max : min; }
  double span() const { return high() - low(); }
};

// The finite values of all series; a degenerate or empty range is widened to a unit span.
AxisRange rangeOfAll(std::span<const std::span<const double>> series);
AxisRange rangeOf(std::initializer_list<std::span<const double>> series);
AxisRange includeValue(AxisRange range, double value);
// Widens [low, high] by fraction of its span at each end; keeps the direction.
AxisRange padded(AxisRange range, double fraction);
AxisRange reversed(AxisRange range);
// range made safe for a PLplot window: PLplot ends the process on a window of no width
// (plwind) or a tick step too small for its values (pldtik), so a degenerate range is
// widened as rangeOfAll does (keeping its direction) and a non-finite one becomes 0..1.
// Every window the axes functions set passes through it.
AxisRange drawableRange(AxisRange range);

struct TickSpacing {
  double step = 1.0;
  int minorPerMajor = 5;
  int decimals = 0;  // of the tick labels
};
TickSpacing chooseTicks(double span, int targetMajorTicks);
std::string formatTickLabel(double value, int decimals);
// A PLplot label callback (plslabelfunc) writing formatTickLabel with these decimals;
// boxes drawn with option "o" use it.
struct TickLabelFormat {
  int xDecimals = 0;
  int yDecimals = 0;
};
void writeTickLabel(PLINT axis, PLFLT value, char* label, PLINT length, PLPointer format);
// Width of the widest tick label of range, in em.
double tickLabelWidth_em(AxisRange range, int targetMajorTicks);

// A rectangle in normalised page coordinates (0..1, y up).
struct PageBox {
  double x0 = 0.0;
  double x1 = 1.0;
  double y0 = 0.0;
  double y1 = 1.0;
};
// region shrunk by margins given in pixels of the page.
PageBox insetBox(const FigureStyle& style, PageBox region, double left_px, double right_px,
                 double bottom_px, double top_px);

struct AxesSpec {
  PageBox frame;
  AxisRange x;
  AxisRange y;
  std::string xLabel;  // with units, e.g. "Horizontal distance X (m)"
  std::string yLabel;
  std::string title;   // above the frame; may be empty
  int targetTicksX = 8;
  int targetTicksY = 6;
  // y is a decade axis: the data and y are log10 of the values, labelled 10^k at every decade.
  bool logY = false;
};

// Margins in pixels that the decorations of spec need around its frame.
struct AxesMargins {
  double left_px = 0.0;
  double bottom_px = 0.0;
  double top_px = 0.0;
  double right_px = 0.0;  // for a second axis (see secondAxisMargin_px)
};
AxesMargins axesMargins(const FigureStyle& style, const AxesSpec& spec);
double secondAxisMargin_px(const FigureStyle& style, AxisRange secondY, int targetTicksY);

// Sets viewport and window of spec and draws the grid; draw data after this.
void beginAxes(PlotStream& stream, const AxesSpec& spec);
// Draws frame, ticks, tick labels, axis labels and title over the data. The title is
// centred over the frame, moved to stay on the page and made smaller if it is wider.
void finishAxes(PlotStream& stream, const AxesSpec& spec);
// Labels the right side of spec's frame with secondY (same viewport, another scale),
// then restores spec's window.
void drawSecondAxis(PlotStream& stream, const AxesSpec& spec, AxisRange secondY,
                    std::string_view label);
// A title centred at height centreY (normalised page coordinate) across the page, smaller
// if it would not fit the page's width.
void drawPageTitle(PlotStream& stream, std::string_view title, double centreY);

// Estimated width of a line of text (UTF-8) in em of its height, at widthPerCharacter_em a
// character: 0.58 em (the default) holds DejaVu Sans' wider texts, so that room made with
// it suffices; titles of the figures average 0.51 em.
double textWidth_em(std::string_view utf8, double widthPerCharacter_em = 0.58);

// User text for PLplot: its escape character '#' doubled, so it prints literally.
std::string plotText(std::string_view text);

}  // namespace buoysim
