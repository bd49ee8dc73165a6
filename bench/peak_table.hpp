// How a snap load converges (issue 22, item 4): one scene with a periodic prescribed top run at
// several element counts and tolerances, and for each run the mean of its cycle maxima of the
// fairlead force |F| and the largest |F| (analysis/cycle_maxima.hpp), beside its steps and
// real-time factor. A reader sees the peak settle as the tolerance and the element length
// shrink, and how far apart the cycle maxima of one run are.
#pragma once

#include <string>
#include <vector>

namespace buoysim::bench {

// Runs `path` with `overrides` at line.elements = each of `elements` and rtol = atol = each of
// `tolerances` (BDF2) and prints the table, with the machine's load.
void printPeakTable(const std::string& path, const std::vector<std::string>& overrides, const std::vector<int>& elements,
                    const std::vector<double>& tolerances);

}  // namespace buoysim::bench
