// The paper's numbers, in one place: Driscoll & Nahon (1996), Tables 1 and 2, tension at
// the buoy in lbs as printed. Only the values legible in the paper are listed; a value
// that is not legible is absent (or NaN), never guessed.
#pragma once

#include <span>

#include "plot/sensitivity_figure.hpp"

namespace buoysim::study {

// Table 1: the three validation cases, simulation and field measurement ("sim/meas").
struct PaperTable1Case {
  int caseNumber = 0;
  double waveHeight_m = 0.0;
  double current_m_s = 0.0;
  const char* scene = "";  // the scene of this case in scenes/
  double simMean_lbf = 0.0, simMax_lbf = 0.0, simMin_lbf = 0.0, simStd_lbf = 0.0;
  double fieldMean_lbf = 0.0, fieldMax_lbf = 0.0, fieldMin_lbf = 0.0, fieldStd_lbf = 0.0;
};
std::span<const PaperTable1Case> paperTable1();

// Table 2: cases 1-5 vary the current at H = 1 m, cases 6-9 the wave height at U = 1 m/s.
// Of its columns, the minimum and the standard deviation are legible for every case.
struct PaperTable2Value {
  int caseNumber = 0;
  double waveHeight_m = 0.0;
  double current_m_s = 0.0;
  TensionStatistic statistic = TensionStatistic::Min;
  double value_lbf = 0.0;
};
std::span<const PaperTable2Value> paperTable2();

}  // namespace buoysim::study
