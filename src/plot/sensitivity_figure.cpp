#include "plot/sensitivity_figure.hpp"

#include <array>
#include <stdexcept>

#include "plot/plot_legend.hpp"
#include "plot/plot_primitives.hpp"
#include "plot/units.hpp"

namespace buoysim {
namespace {

constexpr int kOursSlot = colour_slot::kFamilyFirst;  // blue
constexpr std::array<TensionStatistic, 4> kPanels = {TensionStatistic::Mean, TensionStatistic::Max,
                                                     TensionStatistic::Min, TensionStatistic::Std};

const std::vector<double>& oursOf(const SensitivityFigure& figure, TensionStatistic statistic) {
  switch (statistic) {
    case TensionStatistic::Mean: return figure.mean_N;
    case TensionStatistic::Max: return figure.max_N;
    case TensionStatistic::Min: return figure.min_N;
    case TensionStatistic::Std: return figure.std_N;
  }
  throw std::invalid_argument("unknown statistic");
}

const char* panelTitle(TensionStatistic statistic) {
  switch (statistic) {
    case TensionStatistic::Mean: return "Mean tension";
    case TensionStatistic::Max: return "Maximum tension";
    case TensionStatistic::Min: return "Minimum tension";
    case TensionStatistic::Std: return "Standard deviation of tension";
  }
  throw std::invalid_argument("unknown statistic");
}

std::vector<double> inLbf(const std::vector<double>& values_N) {
  std::vector<double> lbf;
  for (double v : values_N) lbf.push_back(lbfFromNewtons(v));
  return lbf;
}

void validate(const SensitivityFigure& figure) {
  const std::size_t n = figure.parameter.size();
  if (n < 1) throw std::invalid_argument("sensitivity figure: no parameter values");
  for (TensionStatistic s : kPanels) {
    if (oursOf(figure, s).size() != n) {
      throw std::invalid_argument("sensitivity figure: " + std::string(statisticName(s)) +
                                  " needs one value per parameter value");
    }
  }
  if (figure.parameterColumn.empty()) {
    throw std::invalid_argument("sensitivity figure: parameterColumn is empty");
  }
}

CsvTable oursTable(const SensitivityFigure& figure) {
  std::vector<CsvColumn> columns = {{figure.parameterColumn, figure.parameterUnit}};
  for (TensionStatistic s : kPanels) columns.push_back({std::string(statisticName(s)) + "_lbf", "lbf"});
  for (TensionStatistic s : kPanels) columns.push_back({std::string(statisticName(s)) + "_N", "N"});
  CsvTable table(std::move(columns));
  for (std::size_t i = 0; i < figure.parameter.size(); ++i) {
    std::vector<double> row = {figure.parameter[i]};
    for (TensionStatistic s : kPanels) row.push_back(lbfFromNewtons(oursOf(figure, s)[i]));
    for (TensionStatistic s : kPanels) row.push_back(oursOf(figure, s)[i]);
    table.addNumericRow(row);
  }
  return table;
}

CsvTable referenceTable(const SensitivityFigure& figure) {
  CsvTable table({{figure.parameterColumn, figure.parameterUnit},
                  {"statistic", "-"},
                  {"value_lbf", "lbf"},
                  {"value_N", "N"}});
  for (const ReferenceValue& r : figure.reference) {
    table.addRow({CsvTable::formatNumber(r.parameter), std::string(statisticName(r.statistic)),
                  CsvTable::formatNumber(r.value_lbf),
                  CsvTable::formatNumber(newtonsFromLbf(r.value_lbf))});
  }
  return table;
}

void drawPanel(PlotStream& stream, const SensitivityFigure& figure, TensionStatistic statistic,
               const PageBox& region) {
  const FigureStyle& style = stream.style();
  const std::vector<double> ours = inLbf(oursOf(figure, statistic));
  std::vector<double> refX, refY;
  for (const ReferenceValue& r : figure.reference) {
    if (r.statistic != statistic) continue;
    refX.push_back(r.parameter);
    refY.push_back(r.value_lbf);
  }

  AxesSpec spec;
  spec.title = panelTitle(statistic);
  spec.xLabel = figure.parameterLabel;
  spec.yLabel = "Tension (lbf)";
  spec.x = padded(rangeOf({figure.parameter, refX}), 0.05);
  spec.y = rangeOf({ours, refY});
  if (figure.yFromZero) spec.y = includeValue(spec.y, 0.0);
  spec.y = padded(spec.y, 0.08);
  if (figure.yFromZero) spec.y.min = 0.0;
  spec.targetTicksX = 6;
  spec.targetTicksY = 5;
  const AxisRange yNewtons{newtonsFromLbf(spec.y.min), newtonsFromLbf(spec.y.max)};
  const AxesMargins margins = axesMargins(style, spec);
  spec.frame = insetBox(style, region, margins.left_px,
                        secondAxisMargin_px(style, yNewtons, spec.targetTicksY), margins.bottom_px,
                        margins.top_px);

  beginAxes(stream, spec);
  drawPolyline(stream, figure.parameter, ours, kOursSlot, style.lineWidth);
  drawMarkers(stream, figure.parameter, ours, marker::kCircle, kOursSlot, 0.9);
  drawMarkers(stream, refX, refY, marker::kOpenSquare, colour_slot::kReference, 1.3);
  finishAxes(stream, spec);
  drawSecondAxis(stream, spec, yNewtons, "Tension (N)");
}

void draw(PlotStream& stream, const SensitivityFigure& figure) {
  const FigureStyle& style = stream.style();
  const double e = style.fontHeight_px;
  const double titleHeight_px = e * (style.titleScale + 1.0);
  const double legendHeight_px = e * 2.4;
  drawPageTitle(stream, figure.title, 1.0 - 0.5 * titleHeight_px / style.height_px);

  const PageBox grid = insetBox(style, {}, 0.0, 0.0, 0.0, titleHeight_px + legendHeight_px);
  const double midX = 0.5 * (grid.x0 + grid.x1);
  const double midY = 0.5 * (grid.y0 + grid.y1);
  const double gutter = 0.8 * e / style.width_px;  // keeps one panel's N label off the next
  const std::array<PageBox, 4> regions = {PageBox{grid.x0, midX - gutter, midY, grid.y1},
                                          PageBox{midX + gutter, grid.x1, midY, grid.y1},
                                          PageBox{grid.x0, midX - gutter, grid.y0, midY},
                                          PageBox{midX + gutter, grid.x1, grid.y0, midY}};
  for (std::size_t i = 0; i < kPanels.size(); ++i) drawPanel(stream, figure, kPanels[i], regions[i]);

  const std::vector<LegendEntry> legend = {
      lineAndSymbolEntry(figure.oursLabel, kOursSlot, style.lineWidth, marker::kCircle),
      symbolEntry(figure.referenceLabel, colour_slot::kReference, marker::kOpenSquare, 1.3)};
  const double legendTop = grid.y1 + legendHeight_px / style.height_px;
  drawLegend(stream, PageBox{0.0, 1.0, grid.y1, legendTop}, legend, LegendPlacement::TopRow);
}

}  // namespace

std::string_view statisticName(TensionStatistic statistic) {
  switch (statistic) {
    case TensionStatistic::Mean: return "mean";
    case TensionStatistic::Max: return "max";
    case TensionStatistic::Min: return "min";
    case TensionStatistic::Std: return "std";
  }
  throw std::invalid_argument("unknown statistic");
}

FigureFiles writeSensitivityFigure(const FigureOutput& output, const SensitivityFigure& figure) {
  validate(figure);
  const NamedTable tables[] = {{"", oursTable(figure)}, {"reference", referenceTable(figure)}};
  return writeFigure(output, [&figure](PlotStream& stream) { draw(stream, figure); }, tables);
}

}  // namespace buoysim
