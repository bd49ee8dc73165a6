// A continuous colour scale: viridis (colour/viridis.hpp) loaded into PLplot's colour map 1
// and a labelled colour bar. Requires plplotMutex() held.
#pragma once

#include <span>
#include <string_view>

#include "plot/plot_axes.hpp"

namespace buoysim {

// Loads viridisRgb255() into colour map 1 (plcol1(t) then picks viridisRgb255(t)).
void useViridisColourMap(PlotStream& stream);

// Position of value in range as a colour-map coordinate in [0, 1].
double colourCoordinate(AxisRange range, double value);

// Segment k of the polyline (x, y), from point k to k + 1, in the colour of
// segmentValues[k] on range; after useViridisColourMap, in the axes' window.
void drawColouredSegments(PlotStream& stream, std::span<const double> x, std::span<const double> y,
                          std::span<const double> segmentValues, AxisRange range, double width_px);

enum class ColourBarDirection {
  IncreasingUpward,
  IncreasingDownward,  // depth, as on the profiles' depth axis
};

// A vertical colour bar for range at the top left of strip (normalised page coordinates),
// heightFraction of the strip high, with tick labels and label (with units) beside it.
void drawColourBar(PlotStream& stream, const PageBox& strip, AxisRange range,
                   std::string_view label, double heightFraction,
                   ColourBarDirection direction = ColourBarDirection::IncreasingUpward);
// Width in pixels a colour bar of range needs beside a frame.
double colourBarWidth_px(const FigureStyle& style, AxisRange range);

}  // namespace buoysim
