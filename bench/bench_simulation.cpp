// Simulation speed and accuracy: real-time factor (simulated s / wall s, one core; and
// simulated s / CPU s, which a machine shared with other work disturbs less) of the paper's
// scenes per integrator, and whether their statistics converge: each run beside the same run at
// 100x and at 1000x tighter tolerances (convergence_table.hpp); how the cost grows with the
// number of elements; and, with --profile, where one run's steps go (step_profile.hpp). Every
// block states the machine's load. Prints numbers; asserts nothing.
//
//   build/bench_simulation [--quick] [--implicit-only] [--tol RTOL ATOL] [--set KEY=VALUE ...] [--newtons]
//                          [--repeat N] [--profile] [--peak-table [--elements N ...] [--tolerances TOL ...]]
//                          [scene.yaml ...]
//   e.g. the paper buoy in a 200-component JONSWAP sea (issue 10's target, >= 500x):
//   build/bench_simulation --quick --implicit-only --tol 7e-6 7e-6 --set 'waves={type: jonswap, height_m: 1, period_s: 10}' scenes/paper.yaml
//   build/bench_simulation --profile --set line.elements=40 scenes/snap_chain.yaml
//   build/bench_simulation --peak-table scenes/snap_chain.yaml   (issue 22: the snap load against elements and rtol)
//   (default: the paper, Table 1, crossing, twisted and fairlead_airy scenes, BDF2 at 7e-6 (the scenes' default)
//   and 1e-6, Dopri5 at 1e-8; the element scaling on the paper scene). --implicit-only leaves
//   out the Dopri5 runs (for quick A/B comparisons of the implicit method); --set overrides a
//   scene key in every run (e.g. --set line.elements=160); --newtons prints each loose run's
//   statistics in N to 17 digits (for convergence checks); --repeat N times the loose run N
//   times and prints the median real-time factors with the range (a shared or virtual
//   machine's speed wanders by 20 % from run to run); --profile runs one scene at its own
//   integrator and tolerances (or --tol's) and prints the breakdown of its steps; --peak-table
//   runs each scene at every --elements and --tolerances and prints its snap load (peak_table.hpp).
// Exit codes as buoysim's: 0 done (a failed run is a result, printed as FAILED), 1 a runtime
// error, 2 a bad option or scene (with the scene's file, line and column).
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <exception>
#include <system_error>
#include <string>
#include <utility>
#include <vector>

#include "convergence_table.hpp"
#include "core/model/model.hpp"
#include "core/statics/statics.hpp"
#include "machine_load.hpp"
#include "measured_run.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_loader.hpp"
#include "peak_table.hpp"
#include "step_profile.hpp"

namespace {

using namespace buoysim;
using namespace buoysim::bench;

constexpr int kExitOk = 0;
constexpr int kExitRuntimeFailure = 1;
constexpr int kExitBadInput = 2;

// A tolerance: a whole number text (no "1,5" read as 1), positive and finite.
const CLI::Validator kPositiveTolerance(
    [](std::string& text) -> std::string {
      double value = 0.0;
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
      if (error != std::errc() || end != text.data() + text.size() || !(value > 0.0) || !std::isfinite(value))
        return fmt::format("expected a positive number, found '{}'", text);
      return {};
    },
    "POSITIVE");

void scaling(const std::string& path, const std::vector<const char*>& methods) {
  fmt::print("\ncost against the number of elements ({}, 120 s simulated; load {} at the start):\n", path,
             loadAverageText());
  for (int n : {10, 20, 40, 80, 160}) {
    for (const char* method : methods) {
      const double rtol = std::string(method) == "bdf2" ? 1e-6 : 1e-8;
      const SceneDef scene = loadScene(path, {fmt::format("line.elements={}", n), "simulation.duration_s=120",
                                              "simulation.analysis_start_s=20",
                                              fmt::format("simulation.integrator.method={}", method),
                                              fmt::format("simulation.integrator.rtol={}", rtol),
                                              fmt::format("simulation.integrator.atol={}", rtol)});
      const MeasuredRun m = measureRun(scene);
      if (!m.completed()) {
        fmt::print("  n {:4d}  {:<7} FAILED at t = {:.4f} s: {}\n", n, method, m.simulated_s, m.failure);
        continue;
      }
      fmt::print("  n {:4d}  {:<7} RTF {:8.1f} (cpu {:8.1f})  steps {:7d}  mean top tension {:7.2f} lbf\n", n, method,
                 m.wallRealTimeFactor(), m.cpuRealTimeFactor(), m.integrator.acceptedSteps,
                 toPoundsForce(m.top_N.mean()));
    }
  }
  fmt::print("  load {} at the end\n", loadAverageText());
}

struct Options {
  std::vector<std::string> scenes;
  bool quick = false;
  bool implicitOnly = false;
  bool profile = false;
  bool peakTable = false;
  std::vector<int> elements{20, 40, 80, 165};
  std::vector<double> tolerances{1e-4, 1e-5, 1e-6};
  std::vector<std::string> overrides;
  std::pair<double, double> tolerance{0.0, 0.0};
  ConvergenceOptions convergence;
};

int run(const Options& options, bool toleranceGiven) {
  // The 2-D-along-X scenes (the paper's and Table 1's) beside the 3-D ones (waves and current
  // crossing; a current turning with depth).
  std::vector<std::string> scenes = options.scenes;
  if (scenes.empty())
    scenes = {"scenes/paper.yaml",    "scenes/table1_h1_u015.yaml", "scenes/table1_h1_u030.yaml",
              "scenes/table1_h2_u030.yaml", "scenes/crossing.yaml", "scenes/twisted.yaml",
              "scenes/fairlead_airy.yaml"};
  std::vector<std::string> overrides = options.overrides;
  if (options.profile) {
    if (scenes.size() != 1 || options.scenes.empty())
      throw CLI::ValidationError("--profile", "profiles one scene: give exactly one scene file");
    if (toleranceGiven) {
      overrides.push_back(fmt::format("simulation.integrator.rtol={}", options.tolerance.first));
      overrides.push_back(fmt::format("simulation.integrator.atol={}", options.tolerance.second));
    }
    printStepProfile(loadScene(scenes.front(), overrides));
    return kExitOk;
  }
  if (options.peakTable) {
    if (options.scenes.empty())
      throw CLI::ValidationError("--peak-table", "tabulates one or more scenes with a periodic prescribed top: give them");
    for (const std::string& path : scenes) loadScene(path, overrides);
    for (const std::string& path : scenes) printPeakTable(path, overrides, options.elements, options.tolerances);
    return kExitOk;
  }
  // Every scene and --set is checked before the first run, not minutes into the table.
  for (const std::string& path : scenes) loadScene(path, overrides);
  const std::vector<std::pair<double, double>> bdf2Tolerances =
      toleranceGiven ? std::vector<std::pair<double, double>>{options.tolerance}
                     : std::vector<std::pair<double, double>>{{7e-6, 7e-6}, {1e-6, 1e-6}};
  fmt::print("real-time factor and convergence of the statistics over the analysis window (load {} at the start)\n",
             loadAverageText());
  for (const std::string& path : scenes) {
    for (const auto& [rtol, atol] : bdf2Tolerances)
      printConvergenceTable(path, overrides, "bdf2", rtol, atol, options.convergence);
    if (!options.implicitOnly) printConvergenceTable(path, overrides, "dopri5", 1e-8, 1e-8, options.convergence);
  }
  if (!options.quick)
    scaling(scenes.front(),
            options.implicitOnly ? std::vector<const char*>{"bdf2"} : std::vector<const char*>{"bdf2", "dopri5"});
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_simulation: real-time factors and convergence of buoysim's runs, or (--profile) where one "
               "run's steps go. Run from the project root."};
  Options options;
  app.add_flag("--quick", options.quick, "Only the accuracy tables, no element scaling");
  app.add_flag("--implicit-only", options.implicitOnly, "No Dopri5 runs (BDF2 only)");
  CLI::Option* tolerance =
      app.add_option("--tol", options.tolerance,
                     "One BDF2 tolerance pair instead of 7e-6 and 1e-6; with --profile, the scene's rtol and atol")
          ->type_name("RTOL ATOL")
          ->check(kPositiveTolerance);
  app.add_option("--set", options.overrides, "Override a scene key in every run, e.g. --set line.elements=160 "
                                             "(repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  app.add_flag("--newtons", options.convergence.printNewtons, "Print each loose run's statistics in N to 17 digits");
  app.add_option("--repeat", options.convergence.repeat, "Time the loose run N times: median and range")
      ->type_name("N")
      ->check(CLI::Range(1, 1000));
  app.add_flag("--profile", options.profile,
               "Run one scene (its own integrator and tolerances, or --tol's) and print where its steps go");
  app.add_flag("--peak-table", options.peakTable,
               "For each scene (a periodic prescribed top, e.g. scenes/snap_chain.yaml): the mean cycle maximum and "
               "the largest fairlead force at each of --elements and --tolerances (BDF2)");
  app.add_option("--elements", options.elements, "With --peak-table: the element counts (default 20 40 80 165)")
      ->type_name("N ...")
      ->check(CLI::Range(1, 100000));
  app.add_option("--tolerances", options.tolerances, "With --peak-table: rtol = atol of each run (default 1e-4 1e-5 1e-6)")
      ->type_name("TOL ...")
      ->check(kPositiveTolerance);
  app.add_option("scenes", options.scenes, "Scene files (default: the paper's scenes)")->type_name("SCENE.yaml");
  try {
    app.parse(argc, argv);
    return run(options, tolerance->count() > 0);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  } catch (const SceneError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "bench_simulation: error: {}\n", e.what());
    return kExitRuntimeFailure;
  }
}
