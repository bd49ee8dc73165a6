// The largest and smallest value a load takes at the integrator's accepted steps inside the
// analysis window, and when: what a snatch reaches between two output samples (simulate()
// keeps them for the top and the anchor element).
#pragma once

#include <limits>

namespace buoysim {

struct LoadPeaks {
  long steps = 0;  // accepted steps seen in the window; 0: no peaks
  double max_N = -std::numeric_limits<double>::infinity();
  double maxTime_s = 0.0;
  double min_N = std::numeric_limits<double>::infinity();
  double minTime_s = 0.0;

  void add(double t_s, double load_N) {
    ++steps;
    if (load_N > max_N) {
      max_N = load_N;
      maxTime_s = t_s;
    }
    if (load_N < min_N) {
      min_N = load_N;
      minTime_s = t_s;
    }
  }
};

}  // namespace buoysim
