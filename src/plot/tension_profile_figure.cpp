#include "plot/tension_profile_figure.hpp"

#include <stdexcept>

#include "plot/colour_scale.hpp"
#include "plot/plot_legend.hpp"
#include "plot/plot_primitives.hpp"
#include "plot/profile_drawing.hpp"
#include "plot/units.hpp"

namespace buoysim {
namespace {

void validate(const TensionProfileFigure& figure) {
  const std::size_t nodes = figure.x_m.size();
  if (nodes < 2 || figure.z_down_m.size() != nodes || figure.elementTension_N.size() != nodes - 1) {
    throw std::invalid_argument(
        "tension profile: need n + 1 >= 2 node positions and n element tensions (got " +
        std::to_string(nodes) + " x, " + std::to_string(figure.z_down_m.size()) + " z, " +
        std::to_string(figure.elementTension_N.size()) + " tensions)");
  }
}

std::vector<double> tensions_kN(const TensionProfileFigure& figure) {
  std::vector<double> values;
  for (double t : figure.elementTension_N) values.push_back(kilonewtonsFromNewtons(t));
  return values;
}

CsvTable tableOf(const TensionProfileFigure& figure) {
  CsvTable table({{"element", "-"},
                  {figure.horizontal.column("_start_m"), "m"},
                  {"z_start_down_m", "m"},
                  {figure.horizontal.column("_end_m"), "m"},
                  {"z_end_down_m", "m"},
                  {"tension_kN", "kN"}});
  const std::vector<double> kN = tensions_kN(figure);
  for (std::size_t e = 0; e < kN.size(); ++e) {
    table.addRow({std::to_string(e), CsvTable::formatNumber(figure.x_m[e]),
                  CsvTable::formatNumber(figure.z_down_m[e]),
                  CsvTable::formatNumber(figure.x_m[e + 1]),
                  CsvTable::formatNumber(figure.z_down_m[e + 1]), CsvTable::formatNumber(kN[e])});
  }
  return table;
}

void draw(PlotStream& stream, const TensionProfileFigure& figure) {
  const FigureStyle& style = stream.style();
  const std::vector<double> kN = tensions_kN(figure);
  const AxisRange colourRange = figure.tensionRange_kN.value_or(rangeOf({kN}));
  std::vector<LegendEntry> legend;
  if (!figure.clumpNodes.empty()) legend.push_back(clumpLegendEntry(figure.clumpLabel));
  for (const std::string& note : figure.notes) legend.push_back(noteEntry(note));

  ProfileAxesRequest request;
  request.title = figure.title;
  request.xLabel = figure.horizontal.axisLabel;
  request.dataX_m = rangeOf({figure.x_m});
  request.dataZ_down_m = rangeOf({figure.z_down_m});
  request.waterDepth_m = figure.waterDepth_m;
  request.rightMargin_px =
      std::max(colourBarWidth_px(style, colourRange), legendWidth_px(style, legend));
  request.equalAspect = figure.equalAspect;
  const AxesSpec spec = profileAxes(style, request);

  useViridisColourMap(stream);
  beginAxes(stream, spec);
  drawSeaAndSeabed(stream, spec, figure.waterDepth_m);
  drawColouredSegments(stream, figure.x_m, figure.z_down_m, kN, colourRange, 2.0 * style.lineWidth);
  drawClumpMarkers(stream, figure.x_m, figure.z_down_m, figure.clumpNodes);
  finishAxes(stream, spec);

  const PageBox strip{spec.frame.x1, 1.0, spec.frame.y0, spec.frame.y1};
  drawColourBar(stream, strip, colourRange, "Element tension (kN)", 0.7);
  if (!legend.empty()) {
    drawLegend(stream, {spec.frame.x0, spec.frame.x1, spec.frame.y0, spec.frame.y1}, legend,
               LegendPlacement::OutsideRightBottom);
  }
}

}  // namespace

FigureFiles writeTensionProfileFigure(const FigureOutput& output,
                                      const TensionProfileFigure& figure) {
  validate(figure);
  const NamedTable tables[] = {{"", tableOf(figure)}};
  return writeFigure(output, [&figure](PlotStream& stream) { draw(stream, figure); }, tables);
}

}  // namespace buoysim
