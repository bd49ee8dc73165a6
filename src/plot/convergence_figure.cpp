#include "plot/convergence_figure.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "plot/plot_axes.hpp"
#include "plot/plot_legend.hpp"
#include "plot/plot_primitives.hpp"

namespace buoysim {
namespace {

constexpr int kBestSlot = colour_slot::kInk;

// The best objective so far at each point among the points that count (or, with
// counting = false, among the others: a global stage's cheaper runs), feasible ones only;
// none before the first.
std::vector<std::optional<double>> bestSoFar(const ConvergenceFigure& figure, bool counting = true) {
  std::vector<std::optional<double>> best;
  std::optional<double> running;
  for (const ConvergencePoint& point : figure.points) {
    if (point.counts == counting && point.feasible && (!running || point.objective < *running))
      running = point.objective;
    best.push_back(running);
  }
  return best;
}

// A best-so-far series as steps: each value holds until a better one comes, up to the last
// point of its kind.
void drawSteps(PlotStream& stream, const ConvergenceFigure& figure, const std::vector<std::optional<double>>& best,
               bool counting, int lineStyle) {
  std::size_t end = 0;
  for (std::size_t i = 0; i < figure.points.size(); ++i)
    if (figure.points[i].counts == counting) end = i + 1;
  std::vector<double> stepX, stepY;
  for (std::size_t i = 0; i < end; ++i) {
    if (!best[i]) continue;
    if (!stepY.empty() && stepY.back() != *best[i]) {
      stepX.push_back(figure.points[i].evaluation);
      stepY.push_back(stepY.back());
    }
    stepX.push_back(figure.points[i].evaluation);
    stepY.push_back(*best[i]);
  }
  if (stepX.size() >= 2) drawPolyline(stream, stepX, stepY, kBestSlot, stream.style().lineWidth, lineStyle);
}

CsvTable tableOf(const ConvergenceFigure& figure) {
  CsvTable table({{"evaluation", "-"}, {"stage", "-"}, {"objective", "-"}, {"feasible", "-"}, {"best_objective", "-"}});
  const auto best = bestSoFar(figure);
  for (std::size_t i = 0; i < figure.points.size(); ++i) {
    const ConvergencePoint& point = figure.points[i];
    table.addRow({CsvTable::formatNumber(point.evaluation), figure.stages[point.stage],
                  CsvTable::formatNumber(point.objective), point.feasible ? "yes" : "no",
                  best[i] ? CsvTable::formatNumber(*best[i]) : std::string()});
  }
  return table;
}

void draw(PlotStream& stream, const ConvergenceFigure& figure) {
  const FigureStyle& style = stream.style();
  std::vector<LegendEntry> legend;
  for (std::size_t s = 0; s < figure.stages.size(); ++s)
    legend.push_back(symbolEntry(figure.stages[s], colour_slot::kFamilyFirst + static_cast<int>(s % colour_slot::kFamilyCount),
                                 marker::kCircle, 0.6));
  legend.push_back(symbolEntry("violates a constraint", colour_slot::kMuted, marker::kOpenSquare, 0.6));
  legend.push_back(lineEntry("best so far (full runs, constraints met)", kBestSlot, style.lineWidth));
  const auto cheaperBest = bestSoFar(figure, false);
  const bool cheaperRuns = std::any_of(cheaperBest.begin(), cheaperBest.end(), [](const auto& b) { return b.has_value(); });
  if (cheaperRuns)
    legend.push_back(lineEntry("best so far of the global stage's runs", kBestSlot, style.lineWidth,
                               line_style::kShortDash));

  std::vector<double> evaluation, objective;
  for (const ConvergencePoint& point : figure.points) {
    evaluation.push_back(point.evaluation);
    objective.push_back(point.objective);
  }
  AxesSpec spec;
  spec.title = figure.title;
  spec.xLabel = "Evaluation";
  spec.yLabel = figure.objectiveLabel;
  spec.x = includeValue(rangeOf({evaluation}), 0.0);
  // Up to three times the start's objective: a failed or wild evaluation would flatten the rest.
  const auto best = bestSoFar(figure);
  double top = figure.points.empty() ? 1.0 : figure.points.front().objective * 3.0;
  for (const auto& b : best)
    if (b) top = std::max(top, *b * 1.1);
  spec.y = AxisRange{0.0, std::min(top, *std::max_element(objective.begin(), objective.end()) * 1.05)};
  const AxesMargins margins = axesMargins(style, spec);
  spec.frame = insetBox(style, {}, margins.left_px, margins.right_px + legendWidth_px(style, legend),
                        margins.bottom_px, margins.top_px);
  beginAxes(stream, spec);
  for (std::size_t s = 0; s < figure.stages.size(); ++s) {
    std::vector<double> x, y, xOff, yOff;
    for (const ConvergencePoint& point : figure.points) {
      if (point.stage != s || point.objective > spec.y.high()) continue;
      (point.feasible ? x : xOff).push_back(point.evaluation);
      (point.feasible ? y : yOff).push_back(point.objective);
    }
    drawMarkers(stream, x, y, marker::kCircle, colour_slot::kFamilyFirst + static_cast<int>(s % colour_slot::kFamilyCount),
                0.6);
    drawMarkers(stream, xOff, yOff, marker::kOpenSquare, colour_slot::kMuted, 0.6);
  }
  drawSteps(stream, figure, best, true, line_style::kSolid);
  if (cheaperRuns) drawSteps(stream, figure, cheaperBest, false, line_style::kShortDash);
  finishAxes(stream, spec);
  drawLegend(stream, spec.frame, legend, LegendPlacement::OutsideRight);
}

}  // namespace

FigureFiles writeConvergenceFigure(const FigureOutput& output, const ConvergenceFigure& figure) {
  if (figure.points.empty() || figure.stages.empty())
    throw std::invalid_argument("convergence figure: need at least one evaluation and one stage");
  for (const ConvergencePoint& point : figure.points)
    if (point.stage >= figure.stages.size()) throw std::invalid_argument("convergence figure: a point of no stage");
  const NamedTable tables[] = {{"", tableOf(figure)}};
  return writeFigure(output, [&figure](PlotStream& stream) { draw(stream, figure); }, tables);
}

}  // namespace buoysim
