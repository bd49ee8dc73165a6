#include "study/assessment/assessment_figures.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "plot/figure_writer.hpp"
#include "plot/plot_axes.hpp"
#include "plot/plot_legend.hpp"
#include "plot/plot_primitives.hpp"

namespace buoysim::study {

namespace {

constexpr int kConditionSlot = colour_slot::kFamilyFirst;      // blue
constexpr int kStormSlot = colour_slot::kFamilyFirst + 1;      // orange

struct CheckSeries {
  std::vector<double> conditionRun, conditionValue;
  std::vector<double> stormRun, stormValue;
  double limit = 0.0;
};

// The runs' values as the report shows them; a value that is not finite (a sinker never
// pulled horizontally holds without limit) has no marker.
CheckSeries seriesOf(const Assessment& assessment, const AssessmentCheck& check) {
  CheckSeries series;
  series.limit = check.governing.verdict.limit * check.displayScale;
  for (std::size_t r = 0; r < check.perRun.size(); ++r) {
    const double value = check.perRun[r] * check.displayScale;
    if (!std::isfinite(value)) continue;
    const bool storm = assessment.cases[assessment.runs[r].caseIndex].designStorm;
    if (storm && check.key == "fatigue") continue;  // a design storm adds no damage to the year
    (storm ? series.stormRun : series.conditionRun).push_back(static_cast<double>(r + 1));
    (storm ? series.stormValue : series.conditionValue).push_back(value);
  }
  return series;
}

// The quantity each check's runs are plotted by, with its unit.
std::string axisLabel(const AssessmentCheck& check) {
  if (check.key == "fatigue") return "Annual damage added by the run (1/year)";
  if (check.key == "line_safety") return "Least safety factor of the segments";
  if (check.key == "sinker_holding") return "Least holding factor";
  if (check.key == "anchor_uplift") return "Time the anchor is pulled up (%)";
  if (check.key == "chain_on_seabed") return "Chain grounded at the largest pull (m)";
  if (check.key == "reserve_buoyancy")
    return check.unit == "m" ? "Least freeboard (m)" : "Time with the top awash (%)";
  if (check.key == "watch_circle") return "Largest distance from the anchor (m)";
  if (check.key == "light_tilt") return "Largest tilt (deg)";
  return check.title;
}

void draw(PlotStream& stream, const AssessmentCheck& check, const CheckSeries& series, std::size_t runs) {
  const FigureStyle& style = stream.style();
  const bool fatigue = check.key == "fatigue";
  std::vector<LegendEntry> legend;
  if (!series.conditionRun.empty()) legend.push_back(symbolEntry("Site conditions", kConditionSlot, marker::kCircle));
  if (!series.stormRun.empty()) legend.push_back(symbolEntry("Design storm seeds", kStormSlot, marker::kDiamond));
  if (!fatigue) legend.push_back(lineEntry("Criterion", colour_slot::kInk, 1.5, line_style::kLongDash));

  AxesSpec spec;
  spec.title = check.title;
  spec.xLabel = "Run (the conditions in the file's order, then the design storms' seeds)";
  spec.yLabel = axisLabel(check);
  spec.x = {0.5, static_cast<double>(runs) + 0.5};
  spec.y = includeValue(rangeOf({series.conditionValue, series.stormValue}), 0.0);
  if (!fatigue) spec.y = includeValue(spec.y, series.limit);
  spec.y.max += 0.08 * spec.y.span();
  const AxesMargins margins = axesMargins(style, spec);
  spec.frame = insetBox(style, {}, margins.left_px, margins.right_px + legendWidth_px(style, legend),
                        margins.bottom_px, margins.top_px);
  beginAxes(stream, spec);
  if (!fatigue)
    drawSegment(stream, spec.x.low(), series.limit, spec.x.high(), series.limit, colour_slot::kInk, 1.5,
                line_style::kLongDash);
  drawMarkers(stream, series.conditionRun, series.conditionValue, marker::kCircle, kConditionSlot);
  drawMarkers(stream, series.stormRun, series.stormValue, marker::kDiamond, kStormSlot);
  finishAxes(stream, spec);
  drawLegend(stream, spec.frame, legend, LegendPlacement::OutsideRight);
}

CsvTable tableOf(const AssessmentCheck& check) {
  CsvTable table({{"run", "-"}, {"value", check.unit.empty() ? "-" : check.unit}, {"limit", check.unit.empty() ? "-" : check.unit}});
  for (std::size_t r = 0; r < check.perRun.size(); ++r) {
    const double row[] = {static_cast<double>(r + 1), check.perRun[r] * check.displayScale,
                          check.key == "fatigue" ? std::numeric_limits<double>::quiet_NaN()
                                                 : check.governing.verdict.limit * check.displayScale};
    table.addNumericRow(row);
  }
  return table;
}

}  // namespace

ReportFigure assessmentCheckFigure(const Assessment& assessment, const AssessmentCheck& check,
                                   const std::filesystem::path& directory) {
  const CheckSeries series = seriesOf(assessment, check);
  FigureOutput output{directory, "check_" + check.key, FigureStyle{}, {PlotDevice::Svg}};
  const NamedTable tables[] = {{"", tableOf(check)}};
  const FigureFiles files = writeFigure(
      output, [&](PlotStream& stream) { draw(stream, check, series, assessment.runs.size()); }, tables);
  const std::string caption =
      check.key == "fatigue"
          ? "Fatigue: the annual damage each run adds to the most damaged element (the runs' values sum to its "
            "annual damage; design storms add none)."
          : fmt::format("{}: each run's own value against the criterion ({}).", check.title, check.criterion);
  return reportFigureFromFile(files.images.front(), caption);
}

}  // namespace buoysim::study
