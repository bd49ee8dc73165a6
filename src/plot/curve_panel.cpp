#include "plot/curve_panel.hpp"

#include "plot/plot_primitives.hpp"

namespace buoysim {

void drawCurvePanel(PlotStream& stream, AxesSpec spec, PageBox region, std::span<const Curve> curves,
                    std::span<const LegendEntry> notes) {
  const FigureStyle& style = stream.style();
  std::vector<LegendEntry> legend;
  for (const Curve& curve : curves) {
    if (curve.label.empty()) continue;
    legend.push_back(curve.glyph ? symbolEntry(curve.label, curve.colourSlot, curve.glyph, 0.7)
                                 : lineEntry(curve.label, curve.colourSlot, curve.widthScale * style.lineWidth,
                                             curve.lineStyle));
  }
  legend.insert(legend.end(), notes.begin(), notes.end());
  const AxesMargins margins = axesMargins(style, spec);
  spec.frame = insetBox(style, region, margins.left_px, margins.right_px, margins.bottom_px, margins.top_px);
  beginAxes(stream, spec);
  for (const Curve& curve : curves) {
    if (curve.glyph)
      drawMarkers(stream, curve.x, curve.y, curve.glyph, curve.colourSlot, 0.7);
    else
      drawPolyline(stream, curve.x, curve.y, curve.colourSlot, curve.widthScale * style.lineWidth, curve.lineStyle);
  }
  finishAxes(stream, spec);
  drawLegend(stream, spec.frame, legend, LegendPlacement::InsideTopRight);
}

}  // namespace buoysim
