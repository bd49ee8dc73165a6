// A dynamic run: from an initial state (normally the static equilibrium) through the
// output times, with the rope's hysteresis memory updated on accepted steps only.
#pragma once

#include <functional>
#include <span>
#include <vector>
#include <string>

#include "core/frame.hpp"
#include "core/load_peaks.hpp"
#include "core/model/model.hpp"
#include "core/solver/ode.hpp"
#include "core/model/state.hpp"

namespace buoysim {

enum class RunStatus { Completed, Interrupted, Failed };
const char* toString(RunStatus status);

struct SimulationResult {
  RunStatus status = RunStatus::Completed;
  std::string failure;  // why it failed: node/element, time, quantity
  double endTime_s = 0.0;
  IntegratorStats integrator;
  double wallTime_s = 0.0;
  // The top and anchor elements' tensions at every accepted step from simulation.analysis_start_s
  // on: their peaks between the output samples.
  LoadPeaks topTensionAtSteps, anchorTensionAtSteps;
};

// Called for every output frame, in time order. Return false to stop (the run is then
// Interrupted).
using FrameSink = std::function<bool(const Frame&)>;

// What an observer of the integration sees after each accepted step: the step's end time, the
// state there (StateLayout) and every element's strain at it, the ones the hysteresis memory
// was just updated with. Valid during the call only.
struct StepProbe {
  double time_s = 0.0;
  std::span<const double> y;
  std::span<const double> strain;  // n entries, element e joins node e and e + 1
};

// Optional observers of a run (bench_simulation --profile); none by default. They see the
// run, they do not steer it: a run with them takes the same steps as without.
struct SimulationHooks {
  std::function<void(const StepProbe&)> onAcceptedStep;  // after the step's divergence check
  // Count the components that lead the step's local error estimate (IntegratorSettings::
  // recordErrorLeaders; SimulationResult::integrator.errorLeaderSteps): CVODE BDF only.
  bool recordErrorLeaders = false;
};

// Output times k * output_dt_s for k = 0 .. duration/output_dt (the time-series grid).
std::vector<double> outputGrid(const SimulationDef& simulation);

// Integrates from `initial` (its time_s is the start) and calls onFrame at each of the
// increasing outputTimes_s (exact times, from dense output), up to simulation.duration_s.
// Divergence (non-finite or absurd state) ends the run as Failed with the node, time and
// quantity in `failure`; frames already delivered stay valid. `hooks` are called as they say.
SimulationResult simulate(const Model& model, const SimulationDef& simulation, const State& initial,
                          std::span<const double> outputTimes_s, const FrameSink& onFrame,
                          const SimulationHooks& hooks = {});

// simulate() stopped at the last output time instead of simulation.duration_s: for callers
// that want frames only (a video window), nothing after the last one is integrated.
SimulationResult simulateThroughLastOutput(const Model& model, const SimulationDef& simulation, const State& initial,
                                           std::span<const double> outputTimes_s, const FrameSink& onFrame);

}  // namespace buoysim
