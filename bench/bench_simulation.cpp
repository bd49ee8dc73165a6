// Simulation speed and accuracy: real-time factor (simulated s / wall s, one core; and
// simulated s / CPU s, which a machine shared with other work disturbs less) of the
// paper's scenes per integrator, each against the same run at a 100x tighter tolerance, and
// how the cost grows with the number of elements. Prints numbers; asserts nothing.
//
//   build/bench_simulation [--quick] [--implicit-only] [--tol RTOL ATOL] [--set KEY=VALUE ...] [--newtons]
//                          [--repeat N] [scene.yaml ...]
//   e.g. the paper buoy in a 200-component JONSWAP sea (issue 10's target, >= 500x):
//   build/bench_simulation --quick --implicit-only --tol 7e-6 7e-6 --set 'waves={type: jonswap, height_m: 1, period_s: 10}' scenes/paper.yaml
//   (default: the paper, Table 1, crossing, twisted and fairlead_airy scenes, BDF2 at 7e-6 (the scenes' default)
//   and 1e-6, Dopri5 at 1e-8; the element scaling on the paper scene). --implicit-only leaves
//   out the Dopri5 runs (for quick A/B comparisons of the implicit method); --set overrides a
//   scene key in every accuracy run (e.g. --set line.elements=160); --newtons prints each
//   loose run's statistics in N to 17 digits (for convergence checks); --repeat N times the loose
//   run N times and prints the median real-time factors with the range (a shared or virtual
//   machine's speed wanders by 20 % from run to run).
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <string>
#include <vector>

#include "core/model/model.hpp"
#include "core/simulation.hpp"
#include "core/statics/statics.hpp"
#include "analysis/statistics.hpp"
#include "scene/scene_loader.hpp"

namespace {

using namespace buoysim;

struct Measured {
  RunningStatistics top_N;
  double wall_s = 0.0;
  double cpu_s = 0.0;  // the process's CPU time: what the run costs on a core of its own
  long steps = 0;
  long rhsEvaluations = 0;
  double simulated_s = 0.0;
  bool completed = false;
  std::string failure;
};

Measured run(const SceneDef& scene) {
  const Model model(scene.model);
  const StaticsResult statics = solveStatics(model);
  Measured measured;
  const std::vector<double> times = outputGrid(scene.simulation);
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpuStart = std::clock();
  const SimulationResult result = simulate(model, scene.simulation, statics.state, times, [&](const Frame& frame) {
    if (frame.time_s >= scene.simulation.analysis_start_s - 1e-9) measured.top_N.add(frame.topTension_N());
    return true;
  });
  measured.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  measured.cpu_s = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
  measured.steps = result.integrator.acceptedSteps;
  measured.rhsEvaluations = result.integrator.rhsEvaluations;
  measured.simulated_s = result.endTime_s;
  measured.completed = result.status == RunStatus::Completed;
  measured.failure = result.failure;
  return measured;
}

int gRepeat = 1;  // --repeat N: timings of the loose run

struct Timing {
  double wall = 0.0, cpu = 0.0, lowestWall = 0.0, highestWall = 0.0;  // real-time factors
};

// The loose run gRepeat times: the median real-time factors (wall, CPU) and the wall range.
Timing timeRepeated(const SceneDef& scene, const Measured& first) {
  std::vector<double> wall{first.simulated_s / first.wall_s}, cpu{first.simulated_s / first.cpu_s};
  for (int i = 1; i < gRepeat; ++i) {
    const Measured again = run(scene);
    wall.push_back(again.simulated_s / again.wall_s);
    cpu.push_back(again.simulated_s / again.cpu_s);
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[wall.size() / 2], cpu[cpu.size() / 2], wall.front(), wall.back()};
}

bool gPrintNewtons = false;  // --newtons: the loose run's statistics in N to 17 digits

// Relative to the reference, or to `floor` where the reference is smaller: the minimum of a
// line that goes slack (the fairlead scene) is 0 in both runs.
double relative(double value, double reference, double floor = 0.0) {
  return std::abs(value - reference) / std::max(std::abs(reference), floor);
}

void compare(const std::string& path, const std::vector<std::string>& overrides, const char* method, double rtol,
             double atol) {
  auto withTolerance = [&](double r, double a) {
    std::vector<std::string> keys = overrides;
    keys.push_back(fmt::format("simulation.integrator.method={}", method));
    keys.push_back(fmt::format("simulation.integrator.rtol={}", r));
    keys.push_back(fmt::format("simulation.integrator.atol={}", a));
    return keys;
  };
  const SceneDef loose = loadScene(path, withTolerance(rtol, atol));
  const SceneDef tight = loadScene(path, withTolerance(rtol / 100, atol / 100));
  const Measured a = run(loose);
  if (!a.completed) {
    fmt::print("{:<28} {:<7} rtol {:7.0e} atol {:7.0e}  FAILED at t = {:.3f} s: {}\n", path, method, rtol, atol,
               a.simulated_s, a.failure);
    return;
  }
  const Timing timing = timeRepeated(loose, a);
  const Measured b = run(tight);
  const double worst = std::max({relative(a.top_N.mean(), b.top_N.mean()), relative(a.top_N.max(), b.top_N.max()),
                                 relative(a.top_N.min(), b.top_N.min(), 1e-2 * b.top_N.max()),
                                 relative(a.top_N.standardDeviation(), b.top_N.standardDeviation())});
  fmt::print("{:<28} {:<7} rtol {:7.0e} atol {:7.0e}  RTF {:7.0f} (cpu {:7.0f})  steps {:7d}  f-evals {:8d}  mean {:7.2f} max {:7.2f} min {:7.2f} std {:6.3f} lbf"
             "  worst stat diff vs 100x tighter {:.4f} %  (tight RTF {:.0f})\n",
             path, method, rtol, atol, timing.wall, timing.cpu, a.steps, a.rhsEvaluations, toPoundsForce(a.top_N.mean()),
             toPoundsForce(a.top_N.max()), toPoundsForce(a.top_N.min()), toPoundsForce(a.top_N.standardDeviation()),
             100.0 * worst, b.completed ? b.simulated_s / b.wall_s : 0.0);
  if (gRepeat > 1)
    fmt::print("  median of {} runs; wall RTF from {:.0f} to {:.0f}\n", gRepeat, timing.lowestWall, timing.highestWall);
  if (!b.completed) fmt::print("  the tighter run FAILED at t = {:.3f} s: {}\n", b.simulated_s, b.failure);
  if (gPrintNewtons)
    fmt::print("  top tension (N) at rtol {:.0e}: mean {:.17g} max {:.17g} min {:.17g} std {:.17g}\n", rtol,
               a.top_N.mean(), a.top_N.max(), a.top_N.min(), a.top_N.standardDeviation());
}

void scaling(const std::string& path, const std::vector<const char*>& methods) {
  fmt::print("\ncost against the number of elements ({}, 120 s simulated):\n", path);
  for (int n : {10, 20, 40, 80, 160}) {
    for (const char* method : methods) {
      const double rtol = std::string(method) == "bdf2" ? 1e-6 : 1e-8;
      const SceneDef scene = loadScene(path, {fmt::format("line.elements={}", n), "simulation.duration_s=120",
                                              "simulation.analysis_start_s=20",
                                              fmt::format("simulation.integrator.method={}", method),
                                              fmt::format("simulation.integrator.rtol={}", rtol),
                                              fmt::format("simulation.integrator.atol={}", rtol)});
      const Measured m = run(scene);
      fmt::print("  n {:4d}  {:<7} RTF {:8.1f} (cpu {:8.1f})  steps {:7d}  mean top tension {:7.2f} lbf\n", n, method,
                 m.simulated_s / m.wall_s, m.simulated_s / m.cpu_s, m.steps, toPoundsForce(m.top_N.mean()));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  // --quick: only the accuracy table (no element scaling); --tol R A: one BDF2 tolerance pair;
  // --implicit-only: no Dopri5 runs.
  std::vector<std::string> scenes;
  bool quick = false;
  bool implicitOnly = false;
  std::vector<std::string> overrides;
  std::vector<std::pair<double, double>> bdf2Tolerances{{7e-6, 7e-6}, {1e-6, 1e-6}};
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument == "--quick") {
      quick = true;
    } else if (argument == "--implicit-only") {
      implicitOnly = true;
    } else if (argument == "--newtons") {
      gPrintNewtons = true;
    } else if (argument == "--repeat" && i + 1 < argc) {
      gRepeat = std::max(1, std::stoi(argv[++i]));
    } else if (argument == "--set" && i + 1 < argc) {
      overrides.push_back(argv[++i]);
    } else if (argument == "--tol" && i + 2 < argc) {
      bdf2Tolerances = {{std::stod(argv[i + 1]), std::stod(argv[i + 2])}};
      i += 2;
    } else {
      scenes.push_back(argument);
    }
  }
  // The 2-D-along-X scenes (the paper's and Table 1's) beside the 3-D ones (waves and current
  // crossing; a current turning with depth).
  if (scenes.empty())
    scenes = {"scenes/paper.yaml",    "scenes/table1_h1_u015.yaml", "scenes/table1_h1_u030.yaml",
              "scenes/table1_h2_u030.yaml", "scenes/crossing.yaml", "scenes/twisted.yaml",
              "scenes/fairlead_airy.yaml"};
  fmt::print("real-time factor and accuracy (statistics of the top tension over the analysis window):\n");
  for (const std::string& path : scenes) {
    for (const auto& [rtol, atol] : bdf2Tolerances) compare(path, overrides, "bdf2", rtol, atol);
    if (!implicitOnly) compare(path, overrides, "dopri5", 1e-8, 1e-8);
  }
  if (!quick) scaling(scenes.front(), implicitOnly ? std::vector<const char*>{"bdf2"} : std::vector<const char*>{"bdf2", "dopri5"});
  return 0;
}
