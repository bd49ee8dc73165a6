#include "measured_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <vector>

#include "analysis/time_window.hpp"
#include "analysis/top_motion_period.hpp"

namespace buoysim::bench {

MeasuredRun measureRun(const SceneDef& scene) {
  const Model model(scene.model);
  const StaticsResult statics = solveStatics(model);
  return measureRun(model, statics, scene.simulation);
}

MeasuredRun measureRun(const Model& model, const StaticsResult& statics, const SimulationDef& simulation,
                       const SimulationHooks& hooks) {
  MeasuredRun measured;
  measured.staticsConverged = statics.converged;
  const TimeWindow window{simulation.analysis_start_s, simulation.duration_s};
  const bool prescribedTop = model.prescribedTop();
  std::vector<double> windowTime_s, windowFairlead_N;  // for the cycle maxima
  const std::vector<double> times = outputGrid(simulation);
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpuStart = std::clock();
  const SimulationResult result = simulate(
      model, simulation, statics.state, times,
      [&](const Frame& frame) {
        if (!window.contains(frame.time_s)) return true;
        measured.top_N.add(frame.topTension_N());
        if (prescribedTop) {
          const auto& f = frame.fairleadForce_N;
          const double magnitude_N = std::hypot(f[0], f[1], f[2]);
          measured.fairlead_N.add(magnitude_N);
          windowTime_s.push_back(frame.time_s);
          windowFairlead_N.push_back(magnitude_N);
        }
        return true;
      },
      hooks);
  measured.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  measured.cpu_s = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
  measured.integrator = result.integrator;
  measured.topAtSteps = result.topTensionAtSteps;
  measured.simulated_s = result.endTime_s;
  measured.status = result.status;
  measured.failure = result.failure;
  // The same cycles as summary.json's (study/run_recorder): the motion's whole periods in the
  // window up to where the run ended.
  if (const std::optional<double> period_s = periodicTopMotionPeriod_s(model.def.top))
    measured.fairleadCycles = cycleMaxima(windowTime_s, windowFairlead_N, *period_s,
                                          TimeWindow{window.start_s, std::min(window.end_s, result.endTime_s)});
  return measured;
}

}  // namespace buoysim::bench
