// Legends in the house style: white background, light frame, samples that show each
// entry's line and/or symbol exactly as drawn. Requires plplotMutex() held.
#pragma once

#include <span>
#include <string>

#include "plot/plot_axes.hpp"

namespace buoysim {

// Unicode marker glyphs (DejaVu Sans has all of them) used for data symbols.
namespace marker {
inline constexpr const char* kCircle = "●";
inline constexpr const char* kSquare = "■";
inline constexpr const char* kOpenSquare = "□";
inline constexpr const char* kDiamond = "◆";
inline constexpr const char* kOpenDiamond = "◇";
inline constexpr const char* kUpTriangle = "▲";
inline constexpr const char* kDownTriangle = "▼";
}  // namespace marker

struct LegendEntry {
  std::string text;
  int colourSlot = colour_slot::kInk;
  bool line = true;
  int lineStyle = 1;          // PLplot line style (1 solid, 2 short dash, ...)
  double lineWidth_px = 3.0;
  std::string symbol;         // empty: no symbol
  double symbolScale = 1.0;   // relative to the text height
  bool filledBox = false;     // a colour box instead of a line (for shaded areas)
};

LegendEntry lineEntry(std::string text, int colourSlot, double width_px,
                      int lineStyle = 1);
LegendEntry symbolEntry(std::string text, int colourSlot, const char* glyph, double scale = 1.0);
LegendEntry lineAndSymbolEntry(std::string text, int colourSlot, double width_px,
                               const char* glyph);
LegendEntry boxEntry(std::string text, int colourSlot);
// Text alone, with no sample (a remark under the entries).
LegendEntry noteEntry(std::string text);

enum class LegendPlacement {
  OutsideRight,        // beside the frame, top aligned: never covers data
  OutsideRightBottom,  // beside the frame, bottom aligned (below a colour bar)
  TopRow,              // one row, centred at the top inside the given box
  InsideTopRight,
  InsideTopLeft,
  InsideBottomRight,
  InsideBottomLeft,
};

// Width in pixels a one-column legend of entries needs (for OutsideRight margins).
double legendWidth_px(const FigureStyle& style, std::span<const LegendEntry> entries);

// Draws the legend relative to frame (the axes' viewport, which this sets).
void drawLegend(PlotStream& stream, const PageBox& frame, std::span<const LegendEntry> entries,
                LegendPlacement placement);

}  // namespace buoysim
