#include "peak_table.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "machine_load.hpp"
#include "measured_run.hpp"
#include "scene/scene_loader.hpp"

namespace buoysim::bench {

void printPeakTable(const std::string& path, const std::vector<std::string>& overrides, const std::vector<int>& elements,
                    const std::vector<double>& tolerances) {
  fmt::print("\nsnap load of {} against the element count and the tolerance (bdf2, rtol = atol; load {} at the start)\n",
             path, loadAverageText());
  fmt::print("  {:>8} {:>8} {:>9} {:>10} {:>9} {:>22} {:>14} {:>12}\n", "elements", "rtol", "RTF", "steps", "rejected",
             "|F| mean cycle max (N)", "cycle maxima", "|F| max (N)");
  for (const int n : elements) {
    for (const double tolerance : tolerances) {
      std::vector<std::string> keys = overrides;
      keys.push_back(fmt::format("line.elements={}", n));
      keys.push_back("simulation.integrator.method=bdf2");
      keys.push_back(fmt::format("simulation.integrator.rtol={}", tolerance));
      keys.push_back(fmt::format("simulation.integrator.atol={}", tolerance));
      const MeasuredRun m = measureRun(loadScene(path, keys));
      if (!m.completed()) {
        fmt::print("  {:8d} {:8.0e}  FAILED at t = {:.4f} s: {}\n", n, tolerance, m.simulated_s, m.failure);
        continue;
      }
      std::string cycles = "n/a", spread = "";
      if (m.fairleadCycles && m.fairleadCycles->count() > 0) {
        const auto [low, high] = std::minmax_element(m.fairleadCycles->maximum.begin(), m.fairleadCycles->maximum.end());
        cycles = fmt::format("{:.3f}", m.fairleadCycles->meanMaximum());
        spread = fmt::format("{:.1f}-{:.1f}", *low, *high);
      }
      fmt::print("  {:8d} {:8.0e} {:9.1f} {:10d} {:9d} {:>22} {:>14} {:12.3f}\n", n, tolerance, m.wallRealTimeFactor(),
                 m.integrator.acceptedSteps, m.integrator.rejectedSteps, cycles, spread, m.fairlead_N.max());
    }
  }
  fmt::print("  load {} at the end\n", loadAverageText());
}

}  // namespace buoysim::bench
