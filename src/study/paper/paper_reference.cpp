#include "study/paper/paper_reference.hpp"

#include <array>

namespace buoysim::study {

std::span<const PaperTable1Case> paperTable1() {
  // Driscoll & Nahon (1996), Table 1, columns mean/max/min/std, each "sim/meas" in lbs.
  static constexpr std::array<PaperTable1Case, 3> kCases = {{
      {1, 2.0, 0.30, "table1_h2_u030.yaml", 152, 173, 141, 11, 150, 200, 110, 14},
      {2, 1.0, 0.30, "table1_h1_u030.yaml", 136, 139, 133, 2, 140, 180, 110, 10},
      {3, 1.0, 0.15, "table1_h1_u015.yaml", 108, 110, 105, 2, 115, 150, 110, 6},
  }};
  return kCases;
}

std::span<const PaperTable2Value> paperTable2() {
  using enum TensionStatistic;
  // Driscoll & Nahon (1996), Table 2, the "Min Tension" and "Std. Dev. Tension" columns
  // (lbs); current in the table in cm/s (50 ... 300), wave height in m. The OCR keeps one
  // more column (max tension, by its size) in the rows of cases 6 and 8 only: 815 and 1225.
  static constexpr std::array<PaperTable2Value, 20> kValues = {{
      {1, 1.0, 0.5, Min, 191},  {1, 1.0, 0.5, Std, 27},
      {2, 1.0, 1.0, Min, 466},  {2, 1.0, 1.0, Std, 113},
      {3, 1.0, 1.5, Min, 1178}, {3, 1.0, 1.5, Std, 235},
      {4, 1.0, 2.0, Min, 2372}, {4, 1.0, 2.0, Std, 257},
      {5, 1.0, 3.0, Min, 6513}, {5, 1.0, 3.0, Std, 263},
      {6, 0.5, 1.0, Max, 815},  {6, 0.5, 1.0, Min, 565},  {6, 0.5, 1.0, Std, 89},
      {7, 1.0, 1.0, Min, 466},  {7, 1.0, 1.0, Std, 173},
      {8, 2.0, 1.0, Max, 1225}, {8, 2.0, 1.0, Min, 328},  {8, 2.0, 1.0, Std, 320},
      {9, 3.0, 1.0, Min, 213},  {9, 3.0, 1.0, Std, 441},
  }};
  return kValues;
}

}  // namespace buoysim::study
