#include "plot/plot_legend.hpp"

#include <algorithm>
#include <vector>

namespace buoysim {
namespace {

constexpr double kSampleWidth_em = 2.3;

}  // namespace

LegendEntry lineEntry(std::string text, int colourSlot, double width_px, int lineStyle) {
  LegendEntry entry;
  entry.text = std::move(text);
  entry.colourSlot = colourSlot;
  entry.lineWidth_px = width_px;
  entry.lineStyle = lineStyle;
  return entry;
}

LegendEntry symbolEntry(std::string text, int colourSlot, const char* glyph, double scale) {
  LegendEntry entry;
  entry.text = std::move(text);
  entry.colourSlot = colourSlot;
  entry.line = false;
  entry.symbol = glyph;
  entry.symbolScale = scale;
  return entry;
}

LegendEntry lineAndSymbolEntry(std::string text, int colourSlot, double width_px,
                               const char* glyph) {
  LegendEntry entry = lineEntry(std::move(text), colourSlot, width_px);
  entry.symbol = glyph;
  return entry;
}

LegendEntry boxEntry(std::string text, int colourSlot) {
  LegendEntry entry;
  entry.text = std::move(text);
  entry.colourSlot = colourSlot;
  entry.line = false;
  entry.filledBox = true;
  return entry;
}

LegendEntry noteEntry(std::string text) {
  LegendEntry entry;
  entry.text = std::move(text);
  entry.line = false;
  return entry;
}

double legendWidth_px(const FigureStyle& style, std::span<const LegendEntry> entries) {
  double widest_em = 0.0;
  for (const LegendEntry& e : entries) widest_em = std::max(widest_em, textWidth_em(e.text));
  return style.fontHeight_px * (kSampleWidth_em + 2.2 + widest_em);
}

void drawLegend(PlotStream& stream, const PageBox& frame, std::span<const LegendEntry> entries,
                LegendPlacement placement) {
  if (entries.empty()) return;
  plstream& pls = stream.pls();
  const FigureStyle& style = stream.style();
  // Beside the frame: position inside the strip right of it, so the top edges align.
  const bool beside = placement == LegendPlacement::OutsideRight ||
                      placement == LegendPlacement::OutsideRightBottom;
  const PageBox box = beside ? PageBox{frame.x1, 1.0, frame.y0, frame.y1} : frame;
  pls.vpor(box.x0, box.x1, box.y0, box.y1);
  pls.lsty(1);

  const auto n = static_cast<PLINT>(entries.size());
  std::vector<PLINT> options, textColours, boxColours, boxPatterns, lineColours, lineStyles,
      symbolColours, symbolNumbers;
  std::vector<PLFLT> boxScales, boxLineWidths, lineWidths, symbolScales;
  std::vector<std::string> texts, symbols;
  for (const LegendEntry& e : entries) {
    PLINT option = 0;
    if (e.filledBox) {
      option |= PL_LEGEND_COLOR_BOX;
    } else {
      if (e.line) option |= PL_LEGEND_LINE;
      if (!e.symbol.empty()) option |= PL_LEGEND_SYMBOL;
    }
    if (option == 0) option = PL_LEGEND_NONE;
    options.push_back(option);
    textColours.push_back(colour_slot::kInk);
    boxColours.push_back(e.colourSlot);
    boxPatterns.push_back(0);
    boxScales.push_back(0.8);
    boxLineWidths.push_back(1.0);
    lineColours.push_back(e.colourSlot);
    lineStyles.push_back(e.lineStyle);
    lineWidths.push_back(e.lineWidth_px);
    symbolColours.push_back(e.colourSlot);
    symbolScales.push_back(e.symbolScale);
    symbolNumbers.push_back(1);
    texts.push_back(plotText(e.text));
    symbols.push_back(e.symbol.empty() ? std::string(" ") : e.symbol);
  }
  std::vector<const char*> textPointers, symbolPointers;
  for (const auto& t : texts) textPointers.push_back(t.c_str());
  for (const auto& s : symbols) symbolPointers.push_back(s.c_str());

  const double boxWidth_px = (box.x1 - box.x0) * style.width_px;
  const double boxHeight_px = (box.y1 - box.y0) * style.height_px;
  const double sampleWidth = kSampleWidth_em * style.fontHeight_px / boxWidth_px;
  const double gapX = 0.55 * style.fontHeight_px / boxWidth_px;
  const double gapY = 0.6 * style.fontHeight_px / boxHeight_px;

  PLINT position = PL_POSITION_VIEWPORT;
  PLINT rows = n;
  PLINT columns = 1;
  double x = gapX;
  double y = gapY;
  switch (placement) {
    case LegendPlacement::OutsideRight:
      position |= PL_POSITION_INSIDE | PL_POSITION_LEFT | PL_POSITION_TOP;
      x = 2.0 * gapX;
      y = 0.0;
      break;
    case LegendPlacement::OutsideRightBottom:
      position |= PL_POSITION_INSIDE | PL_POSITION_LEFT | PL_POSITION_BOTTOM;
      x = 2.0 * gapX;
      y = 0.0;
      break;
    case LegendPlacement::TopRow:
      position |= PL_POSITION_INSIDE | PL_POSITION_TOP;
      rows = 1;
      columns = n;
      x = 0.0;
      y = 0.0;
      break;
    case LegendPlacement::InsideTopRight:
      position |= PL_POSITION_INSIDE | PL_POSITION_RIGHT | PL_POSITION_TOP;
      break;
    case LegendPlacement::InsideTopLeft:
      position |= PL_POSITION_INSIDE | PL_POSITION_LEFT | PL_POSITION_TOP;
      break;
    case LegendPlacement::InsideBottomRight:
      position |= PL_POSITION_INSIDE | PL_POSITION_RIGHT | PL_POSITION_BOTTOM;
      break;
    case LegendPlacement::InsideBottomLeft:
      position |= PL_POSITION_INSIDE | PL_POSITION_LEFT | PL_POSITION_BOTTOM;
      break;
  }

  PLFLT legendWidth = 0.0;
  PLFLT legendHeight = 0.0;
  pls.legend(&legendWidth, &legendHeight, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
             position, x, y, sampleWidth, colour_slot::kBackground, colour_slot::kGrid, 1, rows,
             columns, n, options.data(), 0.7, 1.0, 1.9, 0.0, textColours.data(),
             textPointers.data(), boxColours.data(), boxPatterns.data(), boxScales.data(),
             boxLineWidths.data(), lineColours.data(), lineStyles.data(), lineWidths.data(),
             symbolColours.data(), symbolScales.data(), symbolNumbers.data(),
             symbolPointers.data());
  pls.lsty(1);
  pls.col0(colour_slot::kInk);
}

}  // namespace buoysim
