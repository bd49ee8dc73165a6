// One timed run of a scene as the benchmarks measure it: its real-time factors, the
// integrator's counters and the statistics whose convergence they judge, over the scene's
// analysis window: the top tension's, and a prescribed top's fairlead force |F| and, for a
// periodic top motion, its cycle maxima.
#pragma once

#include <optional>
#include <string>

#include "analysis/cycle_maxima.hpp"
#include "analysis/statistics.hpp"
#include "core/model/model.hpp"
#include "core/simulation.hpp"
#include "core/statics/statics.hpp"
#include "scene/scene_def.hpp"

namespace buoysim::bench {

struct MeasuredRun {
  RunningStatistics top_N;
  RunningStatistics fairlead_N;               // |F| of a prescribed top; empty for a buoy
  std::optional<CycleMaxima> fairleadCycles;  // a periodic top motion: |F|'s maximum per period
  LoadPeaks topAtSteps;  // the top tension at every accepted step of the window: its peaks between samples
  double wall_s = 0.0;
  double cpu_s = 0.0;  // the process's CPU time: what the run costs on a core of its own
  double simulated_s = 0.0;
  IntegratorStats integrator;
  RunStatus status = RunStatus::Completed;
  std::string failure;
  bool staticsConverged = true;

  bool completed() const { return status == RunStatus::Completed; }
  // Simulated s per wall s and per CPU s: for a completed run only (a failed one did not
  // simulate what it was asked to, and its speed says nothing of the scene's).
  double wallRealTimeFactor() const { return simulated_s / wall_s; }
  double cpuRealTimeFactor() const { return simulated_s / cpu_s; }
};

// The scene's model and statics, then the timed run (the statics are not timed).
MeasuredRun measureRun(const SceneDef& scene);
// The timed run from a built model and its statics, with optional observers of its steps.
MeasuredRun measureRun(const Model& model, const StaticsResult& statics, const SimulationDef& simulation,
                       const SimulationHooks& hooks = {});

}  // namespace buoysim::bench
