// A dynamic run: from an initial state (normally the static equilibrium) through the
// output times, with the rope's hysteresis memory updated on accepted steps only.
#pragma once

#include <functional>
#include <span>
#include <vector>
#include <string>

#include "core/frame.hpp"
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
};

// Called for every output frame, in time order. Return false to stop (the run is then
// Interrupted).
using FrameSink = std::function<bool(const Frame&)>;

// Output times k * output_dt_s for k = 0 .. duration/output_dt (the time-series grid).
std::vector<double> outputGrid(const SimulationDef& simulation);

// Integrates from `initial` (its time_s is the start) and calls onFrame at each of the
// increasing outputTimes_s (exact times, from dense output), up to simulation.duration_s.
// Divergence (non-finite or absurd state) ends the run as Failed with the node, time and
// quantity in `failure`; frames already delivered stay valid.
SimulationResult simulate(const Model& model, const SimulationDef& simulation, const State& initial,
                          std::span<const double> outputTimes_s, const FrameSink& onFrame);

// simulate() stopped at the last output time instead of simulation.duration_s: for callers
// that want frames only (a video window), nothing after the last one is integrated.
SimulationResult simulateThroughLastOutput(const Model& model, const SimulationDef& simulation, const State& initial,
                                           std::span<const double> outputTimes_s, const FrameSink& onFrame);

}  // namespace buoysim
