#include "convergence_table.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "machine_load.hpp"
#include "measured_run.hpp"
#include "scene/scene_loader.hpp"

namespace buoysim::bench {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One statistic of a run, with the maximum of its signal over the window (the scale of the
// ~0 rule).
struct NamedStatistic {
  std::string name;
  double value_N = 0.0;
  double signalMaximum_N = 0.0;
};

void addStatisticsOf(std::vector<NamedStatistic>& rows, const std::string& signal, const RunningStatistics& s) {
  if (s.count() == 0) return;
  rows.push_back({signal + " mean", s.mean(), s.max()});
  rows.push_back({signal + " max", s.max(), s.max()});
  rows.push_back({signal + " min", s.min(), s.max()});
  rows.push_back({signal + " std", s.standardDeviation(), s.max()});
}

std::vector<NamedStatistic> statisticsOf(const MeasuredRun& run) {
  std::vector<NamedStatistic> rows;
  addStatisticsOf(rows, "top tension", run.top_N);
  if (run.topAtSteps.steps > 0) {
    rows.push_back({"top tension max at steps", run.topAtSteps.max_N, run.topAtSteps.max_N});
    rows.push_back({"top tension min at steps", run.topAtSteps.min_N, run.topAtSteps.max_N});
  }
  addStatisticsOf(rows, "|fairlead force|", run.fairlead_N);
  if (run.fairleadCycles && run.fairleadCycles->count() > 0)
    rows.push_back({fmt::format("|F| mean of {} cycle maxima", run.fairleadCycles->count()),
                    run.fairleadCycles->meanMaximum(), run.fairlead_N.max()});
  return rows;
}

// |value - reference| as a share of the reference, or of the signal's maximum where the
// reference is below 1 % of it.
struct Difference {
  double share = kNaN;
  bool ofMaximum = false;
};

Difference difference(const NamedStatistic& value, const NamedStatistic& reference) {
  const double gap_N = std::abs(value.value_N - reference.value_N);
  if (std::abs(reference.value_N) < 0.01 * reference.signalMaximum_N)
    return {gap_N / reference.signalMaximum_N, true};
  if (reference.value_N == 0.0) return {gap_N == 0.0 ? 0.0 : kNaN, false};
  return {gap_N / std::abs(reference.value_N), false};
}

std::string differenceText(const std::optional<Difference>& d) {
  if (!d) return fmt::format("{:>17}", "n/a");
  return fmt::format("{:11.2e} %{:<4}", 100.0 * d->share, d->ofMaximum ? " max" : "");
}

// tolerance / factor as the decimal a reader would write: 1e-4 / 1000 is 1.0000000000000001e-07
// in binary, one unit in the last place from 1e-7, and a snapping chain's run at the one differs
// from the run at the other by 0.2-0.3 % in its mean cycle maximum (bench/snap_loads.md). Rounded
// to 12 digits, the tighter run of one table is the run that --tol or --peak-table give.
double tighter(double tolerance, double factor) {
  return std::stod(fmt::format("{:.12g}", tolerance / factor));
}

// Runs and their statistics are comparable when they cover the same window, i.e. completed.
struct Compared {
  std::string label;
  double rtol = 0.0, atol = 0.0;
  MeasuredRun run;
};

void printRunLine(const Compared& c, const ConvergenceOptions& options, const std::vector<MeasuredRun>& repeats) {
  const MeasuredRun& m = c.run;
  fmt::print("  {:<6} rtol {:7.0e} atol {:7.0e}  ", c.label, c.rtol, c.atol);
  if (!m.completed()) {
    fmt::print("{} at t = {:.4f} s after {} steps ({} rejected): {}\n",
               m.status == RunStatus::Failed ? "FAILED" : "INTERRUPTED", m.simulated_s, m.integrator.acceptedSteps,
               m.integrator.rejectedSteps, m.failure);
    return;
  }
  std::vector<double> wall{m.wallRealTimeFactor()}, cpu{m.cpuRealTimeFactor()};
  for (const MeasuredRun& again : repeats) {
    wall.push_back(again.wallRealTimeFactor());
    cpu.push_back(again.cpuRealTimeFactor());
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  fmt::print("RTF {:8.1f} (cpu {:8.1f})  steps {:8d}  rejected {:7d}  f-evals {:9d}  Jacobians {:7d}  Newton its {:8d}",
             wall[wall.size() / 2], cpu[cpu.size() / 2], m.integrator.acceptedSteps, m.integrator.rejectedSteps,
             m.integrator.rhsEvaluations, m.integrator.jacobianEvaluations, m.integrator.linearSolves);
  if (!repeats.empty())
    fmt::print("  (median of {} runs, wall RTF {:.1f} to {:.1f})", options.repeat, wall.front(), wall.back());
  if (!m.staticsConverged) fmt::print("  statics NOT converged");
  fmt::print("\n");
}

}  // namespace

bool printConvergenceTable(const std::string& path, const std::vector<std::string>& overrides, const char* method,
                           double rtol, double atol, const ConvergenceOptions& options) {
  auto sceneAt = [&](double r, double a) {
    std::vector<std::string> keys = overrides;
    keys.push_back(fmt::format("simulation.integrator.method={}", method));
    keys.push_back(fmt::format("simulation.integrator.rtol={}", r));
    keys.push_back(fmt::format("simulation.integrator.atol={}", a));
    return loadScene(path, keys);
  };
  const SceneDef scene = sceneAt(rtol, atol);
  fmt::print("\n{}  {}  rtol {:.0e} atol {:.0e}  (statistics over t = {:g}-{:g} s; load {} at the start)\n", path,
             method, rtol, atol, scene.simulation.analysis_start_s, scene.simulation.duration_s, loadAverageText());

  std::vector<Compared> runs;
  runs.push_back({"run", rtol, atol, measureRun(scene)});
  std::vector<MeasuredRun> repeats;
  if (runs.front().run.completed())
    for (int i = 1; i < options.repeat; ++i) repeats.push_back(measureRun(scene));
  printRunLine(runs.front(), options, repeats);
  // A failed run has nothing to compare; a failed 100x run leaves the 1000x one nothing either.
  for (const double factor : {100.0, 1000.0}) {
    if (!runs.back().run.completed()) break;
    const double r = tighter(rtol, factor), a = tighter(atol, factor);
    runs.push_back({fmt::format("{:g}x", factor), r, a, measureRun(sceneAt(r, a))});
    printRunLine(runs.back(), options, {});
  }
  const bool completed = runs.front().run.completed();
  std::vector<std::vector<NamedStatistic>> statistics;  // of the completed runs: a failed one is the last
  for (const Compared& c : runs)
    if (c.run.completed()) statistics.push_back(statisticsOf(c.run));
  if (completed && statistics.size() == 1)
    fmt::print("  no convergence table: the {} run did not complete\n", runs.back().label);
  if (statistics.size() > 1) {
    fmt::print("  {:<30} {:>14} {:>14} {:>14} {:>17} {:>17}\n", "statistic (N)", "run", "100x", "1000x",
               "run vs 100x", "100x vs 1000x");
    struct Worst {
      double share = -1.0;
      std::string name;
    } worstFirst, worstSecond;
    int notConverging = 0;
    const std::vector<NamedStatistic>& rows = statistics.front();
    for (std::size_t k = 0; k < rows.size(); ++k) {
      auto valueIn = [&](std::size_t r) {
        return r < statistics.size() && k < statistics[r].size() ? fmt::format("{:14.7g}", statistics[r][k].value_N)
                                                                  : fmt::format("{:>14}", "n/a");
      };
      std::optional<Difference> first, second;
      if (statistics.size() > 1 && k < statistics[1].size()) first = difference(rows[k], statistics[1][k]);
      if (statistics.size() > 2 && k < statistics[2].size()) second = difference(statistics[1][k], statistics[2][k]);
      // Two runs that agree exactly (a slack line's minimum, 0 in every run) are converged.
      const bool worse = first && second && second->share >= first->share && second->share > 0.0;
      notConverging += worse ? 1 : 0;
      fmt::print("  {:<30} {} {} {} {} {}{}\n", rows[k].name, valueIn(0), valueIn(1), valueIn(2), differenceText(first),
                 differenceText(second), worse ? "  <- no closer" : "");
      if (first && first->share > worstFirst.share) worstFirst = {first->share, rows[k].name};
      if (second && second->share > worstSecond.share) worstSecond = {second->share, rows[k].name};
    }
    if (worstFirst.share >= 0.0)
      fmt::print("  worst: run vs 100x {:.3g} % ({})", 100.0 * worstFirst.share, worstFirst.name);
    if (worstSecond.share >= 0.0)
      fmt::print(", 100x vs 1000x {:.3g} % ({}): {}", 100.0 * worstSecond.share, worstSecond.name,
                 worstSecond.share < worstFirst.share
                     ? fmt::format("the worst converges ({:.3g}x closer)", worstFirst.share / worstSecond.share)
                     : std::string("the worst is NOT CONVERGING"));
    if (notConverging > 0)
      fmt::print("; {} of {} statistics no closer at 100x than at the run", notConverging, rows.size());
    fmt::print("\n");
  }
  if (completed && options.printNewtons)
    for (const NamedStatistic& s : statisticsOf(runs.front().run))
      fmt::print("  run's {} (N): {:.17g}\n", s.name, s.value_N);
  fmt::print("  load {} at the end\n", loadAverageText());
  return completed;
}

}  // namespace buoysim::bench
