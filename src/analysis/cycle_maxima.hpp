// The largest value of a signal in each whole period of a periodic excitation: a prescribed
// top's motion drives the line through one snatch a cycle, and the design load is the mean of
// the cycle maxima (issue 22: "the mean of the five cycle maxima of the fairlead force").
// Cycle k is [origin + k T, origin + (k + 1) T), half open as a periodic signal's phase is, so
// that a sample on a boundary belongs to one cycle only. Only the cycles that lie wholly inside
// the window count: a partial one at either end would report the maximum of part of a cycle.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "analysis/time_window.hpp"

namespace buoysim {

struct CycleMaxima {
  double period_s = 0.0;
  std::vector<double> start_s;        // each whole cycle's start, in time order
  std::vector<double> maximum;        // the largest sample in it
  std::vector<double> maximumTime_s;  // the first sample at that maximum

  std::size_t count() const { return maximum.size(); }
  // The mean of the cycle maxima; NaN without a whole cycle.
  double meanMaximum() const;
};

// Samples at increasing times; the window's ends are whole-cycle limits (within
// kTimeTolerance_s). A cycle without a sample in it (samples sparser than the period) is left
// out. Throws std::invalid_argument for spans of different sizes, a period that is not positive
// and finite, or times that decrease.
CycleMaxima cycleMaxima(std::span<const double> time_s, std::span<const double> value, double period_s,
                        const TimeWindow& window, double origin_s = 0.0);

}  // namespace buoysim
