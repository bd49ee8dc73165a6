// Whether a run's statistics converge (issue 22, item 3): a scene at one tolerance beside the
// same scene at 100x and at 1000x tighter tolerances. For each statistic the table gives the
// run's difference to the 100x run and the 100x run's to the 1000x one: statistics that
// converge differ far less in the second column than in the first; a second column as large
// as the first says the 100x run is no closer to a converged answer than the run is.
// A statistic whose reference is below 1 % of its signal's maximum (the minimum of a line that
// goes slack, 0 in every run) is judged in absolute terms, as a share of that maximum.
#pragma once

#include <string>
#include <vector>

namespace buoysim::bench {

struct ConvergenceOptions {
  int repeat = 1;             // the run's timing: the median of this many runs, with the range
  bool printNewtons = false;  // the run's statistics in N to 17 digits too
};

// Loads `path` with `overrides` and the method and tolerances, runs it three times (and the
// run `repeat` times more for its timing) and prints the table. A failed run is reported as
// failed, with its message and no real-time factor; what it could not be compared with is left
// out. Returns whether the run (at rtol, atol) completed.
bool printConvergenceTable(const std::string& path, const std::vector<std::string>& overrides, const char* method,
                           double rtol, double atol, const ConvergenceOptions& options);

}  // namespace buoysim::bench
