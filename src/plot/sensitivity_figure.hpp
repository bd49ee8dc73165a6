// Sensitivity of the top tension to a swept parameter (the paper's Fig. 7 and 8): mean,
// maximum, minimum and standard deviation in four panels, in lbf as the paper with N on
// the right axis, and the paper's values as distinct markers beside ours.
#pragma once

#include <string>
#include <vector>

#include "plot/figure_writer.hpp"

namespace buoysim {

enum class TensionStatistic { Mean, Max, Min, Std };

struct ReferenceValue {
  double parameter = 0.0;  // in the swept parameter's unit
  TensionStatistic statistic = TensionStatistic::Mean;
  double value_lbf = 0.0;  // as printed in the paper
};

struct SensitivityFigure {
  std::string title;           // e.g. "Variation of top tension with current, H = 1 m, T = 10 s"
  std::string parameterLabel;  // axis label with units, e.g. "Current speed U (m/s)"
  std::string parameterColumn; // CSV column name with units, e.g. "current_m_s"
  std::string parameterUnit;   // e.g. "m/s"
  std::vector<double> parameter;
  std::vector<double> mean_N;  // one per parameter value (top tension over the window)
  std::vector<double> max_N;
  std::vector<double> min_N;
  std::vector<double> std_N;
  std::vector<ReferenceValue> reference;
  bool yFromZero = true;       // panels' tension axes start at zero
  std::string oursLabel = "This model (buoysim)";
  std::string referenceLabel = "Driscoll & Nahon (1996)";
};

// Writes <name>.png/.svg, <name>.csv (parameter, mean/max/min/std in lbf, then in N) and
// <name>_reference.csv (parameter, statistic, value_lbf, value_N).
FigureFiles writeSensitivityFigure(const FigureOutput& output, const SensitivityFigure& figure);

std::string_view statisticName(TensionStatistic statistic);  // "mean", "max", "min", "std"

}  // namespace buoysim
