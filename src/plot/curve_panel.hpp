// A panel of curves and markers on one pair of axes with a legend in its top right corner:
// what the spectra and exceedance figures of an irregular-sea run draw.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "plot/plot_axes.hpp"
#include "plot/plot_legend.hpp"

namespace buoysim {

struct Curve {
  std::string label;           // for the legend; empty: not listed
  std::vector<double> x, y;    // y in log10 units on a decade axis
  int colourSlot = 0;
  double widthScale = 1.0;     // of the style's line width
  int lineStyle = 1;           // line_style::
  const char* glyph = nullptr; // markers at the points instead of a line
};

// Draws the curves in region (page coordinates) with axes as spec says (its frame is set
// here, leaving room for the labels); spec.x and spec.y are the data window. Requires
// plplotMutex() held.
void drawCurvePanel(PlotStream& stream, AxesSpec spec, PageBox region, std::span<const Curve> curves,
                    std::span<const LegendEntry> notes = {});

}  // namespace buoysim
