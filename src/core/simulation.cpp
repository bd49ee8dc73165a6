#include "core/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "core/body/spar_pose.hpp"
#include "core/line/dynamics.hpp"
#include "core/model/state.hpp"

namespace buoysim {

namespace {

// Past these the state is not physics any more but a diverging integration.
constexpr double kAbsurdStrain = 1.0;        // 100 % stretch
constexpr double kAbsurdSpeed_m_s = 100.0;
constexpr double kCapsizeTilt_rad = 80.0 * std::numbers::pi / 180.0;

class DivergenceError : public std::runtime_error {
 public:
  DivergenceError(const std::string& message, double t_s) : std::runtime_error(message), time_s(t_s) {}
  double time_s;  // the accepted step's end where the state was found diverged
};

// Stops the run with the node or element, the time and the quantity that went wrong.
void checkState(const Model& model, double t_s, std::span<const double> state, std::span<const double> strain) {
  const std::span<const double> y = lineState(model, state);
  if (model.hasSpar) {  // the attitude's angles are singular at a pitch of 90 degrees (spar_pose.hpp)
    const double cosTilt = std::cos(state[SparStateLayout::kRoll]) * std::cos(state[SparStateLayout::kPitch]);
    if (!(cosTilt > std::cos(kCapsizeTilt_rad)))
      throw DivergenceError(fmt::format("the spar capsized at t = {:.6f} s: its axis is tilted {:.1f} deg from the "
                                        "vertical (roll {} rad, pitch {} rad); the run stops beyond {:.0f} deg",
                                        t_s, std::acos(std::clamp(cosTilt, -1.0, 1.0)) * 180.0 / std::numbers::pi,
                                        state[SparStateLayout::kRoll], state[SparStateLayout::kPitch],
                                        kCapsizeTilt_rad * 180.0 / std::numbers::pi),
                            t_s);
  }
  static constexpr const char* kQuantity[] = {"X position", "Y position", "Z position",
                                              "X velocity", "Y velocity", "Z velocity"};
  for (int i = 0; i < model.freeNodeCount(); ++i) {
    for (int c = 0; c < StateLayout::kPerNode; ++c) {
      const double value = y[StateLayout::kPerNode * i + c];
      const bool isVelocity = c >= StateLayout::kVX;
      if (!std::isfinite(value) || (isVelocity && std::abs(value) > kAbsurdSpeed_m_s))
        throw DivergenceError(fmt::format("diverged at t = {:.6f} s: node {} (arc {:.3f} m from the buoy) has {} {}{}",
                                          t_s, i, model.nodeArc_m[i], kQuantity[c], value,
                                          isVelocity ? " m/s" : " m"),
                              t_s);
    }
  }
  for (int e = 0; e < model.elementCount(); ++e)
      if (!(std::abs(strain[e]) <= kAbsurdStrain))
      throw DivergenceError(fmt::format("diverged at t = {:.6f} s: element {} (nodes {}-{}) has strain {}", t_s, e, e,
                                        e + 1, strain[e]),
                            t_s);
}

// The step control measures each node's horizontal position and velocity as vectors (and
// its Z apart): invariant under rotations about the vertical, and a scene whose Y stays 0 is
// stepped exactly as the 2-D model was (ErrorMeasure).
// A spar's roll and pitch are one group (its tilt), its yaw another, and their rates likewise.
std::vector<int> stateErrorGroups(const Model& model) {
  using L = StateLayout;
  std::vector<int> groupOf(static_cast<size_t>(model.stateSize()));
  const int headGroups = model.hasSpar ? 4 : 0;
  if (model.hasSpar) {
    using H = SparStateLayout;
    groupOf[H::kRoll] = groupOf[H::kPitch] = 0;
    groupOf[H::kYaw] = 1;
    groupOf[H::kRates + H::kRoll] = groupOf[H::kRates + H::kPitch] = 2;
    groupOf[H::kRates + H::kYaw] = 3;
  }
  for (int i = 0; i < model.freeNodeCount(); ++i) {
    int* node = &groupOf[model.lineStateOffset() + L::kPerNode * i];
    node[L::kX] = node[L::kY] = headGroups + 4 * i;
    node[L::kZ] = headGroups + 4 * i + 1;
    node[L::kVX] = node[L::kVY] = headGroups + 4 * i + 2;
    node[L::kVZ] = headGroups + 4 * i + 3;
  }
  return groupOf;
}

IntegratorSettings settingsFor(const IntegratorDef& def) {
  IntegratorSettings settings;
  settings.method = def.method;
  settings.rtol = def.rtol;
  settings.atol = def.atol;
  settings.maxStep_s = def.max_step_s;
  settings.minStep_s = def.min_step_s;
  settings.fixedStep_s = def.step_s;
  settings.rhoInfinity = def.rho_infinity;
  return settings;
}

}  // namespace

const char* toString(RunStatus status) {
  switch (status) {
    case RunStatus::Completed: return "completed";
    case RunStatus::Interrupted: return "interrupted";
    case RunStatus::Failed: return "failed";
  }
  return "unknown";
}

std::vector<double> outputGrid(const SimulationDef& simulation) {
  const long count = std::lround(std::floor(simulation.duration_s / simulation.output_dt_s + 1e-9));
  std::vector<double> times(static_cast<size_t>(count + 1));
  for (long k = 0; k <= count; ++k) times[k] = static_cast<double>(k) * simulation.output_dt_s;
  return times;
}

SimulationResult simulate(const Model& model, const SimulationDef& simulation, const State& initial,
                          std::span<const double> outputTimes_s, const FrameSink& onFrame,
                          const SimulationHooks& hooks) {
  const auto wallStart = std::chrono::steady_clock::now();
  const int n = model.elementCount();
  Dynamics dynamics(model, model.ocean);
  Dynamics frameDynamics(model, model.ocean);
  std::vector<double> maxStrain = initial.maxStrain;
  // Outputs inside a step see the memory the step itself was integrated with.
  std::vector<double> stepMaxStrain = maxStrain;
  std::vector<double> strain(n, 0.0);
  SinkerMemory sinker = initial.sinker;  // the same rule for a sinker's friction history
  dynamics.setSinkerMemory(sinker);
  frameDynamics.setSinkerMemory(sinker);

  OdeProblem problem;
  problem.dimension = model.stateSize();
  // A spar's head block reaches the line's node 1, two blocks on (KinematicMatrix's head reach).
  const int bandwidth = model.hasSpar ? 3 * StateLayout::kPerNode - 1 : StateLayout::kBandwidth;
  problem.lowerBandwidth = bandwidth;
  problem.upperBandwidth = bandwidth;
  problem.kinematicBlockSize = StateLayout::kPerNode / 2;  // [X, Y, Z, dX/dt, dY/dt, dZ/dt] per node
  problem.kinematicHeadReach = model.hasSpar;
  problem.errorGroupOf = stateErrorGroups(model);
  problem.rhs = [&](double t_s, std::span<const double> y, std::span<double> dydt) {
    dynamics.derivatives(t_s, y, maxStrain, dydt);
  };
  problem.kinematicJacobian = [&](double t_s, std::span<const double> y, KinematicMatrix& jacobian) {
    dynamics.jacobian(t_s, y, maxStrain, jacobian);
  };
  SimulationResult result;
  // Hysteresis memory changes on accepted steps only. At the step's end the tension is
  // unchanged by the update (the elastic line meets the virgin curve at the new maximum).
  const StepCallback onStep = [&](double t_s, std::span<const double> y) {
    stepMaxStrain = maxStrain;
    computeStrains(model, t_s, y, strain);
    checkState(model, t_s, y, strain);
    if (hooks.onAcceptedStep) hooks.onAcceptedStep(StepProbe{t_s, y, strain});
    if (t_s >= simulation.analysis_start_s) {  // with the memory the step was integrated with
      result.topTensionAtSteps.add(t_s, elementTensionAt_N(model, t_s, y, maxStrain, 0));
      result.anchorTensionAtSteps.add(t_s, elementTensionAt_N(model, t_s, y, maxStrain, n - 1));
    }
    for (int e = 0; e < n; ++e) maxStrain[e] = std::max(maxStrain[e], strain[e]);
    if (model.hasSinker) {
      frameDynamics.setSinkerMemory(sinker);
      const int s = model.sinkerNode();
      const std::span<const double> line = lineState(model, y);
      sinker = sinkerMemoryAfterStep(model, sinker, StateLayout::position(line, s), StateLayout::velocity(line, s));
      dynamics.setSinkerMemory(sinker);
    }
  };
  const OutputCallback onOutput = [&](double t_s, std::span<const double> y) {
    return onFrame(captureFrame(frameDynamics, t_s, y, stepMaxStrain));
  };

  std::vector<double> times;
  for (double t : outputTimes_s)
    if (t >= initial.time_s && t <= simulation.duration_s + 1e-9) times.push_back(t);

  IntegratorSettings settings = settingsFor(simulation.integrator);
  settings.recordErrorLeaders = hooks.recordErrorLeaders;
  std::unique_ptr<Integrator> integrator = makeIntegrator(problem, settings);
  const double lastTime_s = times.empty() ? initial.time_s : times.back();
  try {
    result.endTime_s = integrator->integrate(initial.time_s, initial.y, times, onStep, onOutput);
    result.status = result.endTime_s < lastTime_s ? RunStatus::Interrupted : RunStatus::Completed;
  } catch (const DivergenceError& e) {
    result.status = RunStatus::Failed;
    result.failure = e.what();
    result.endTime_s = e.time_s;
  } catch (const StepSizeError& e) {
    result.status = RunStatus::Failed;
    result.failure = e.what();
    result.endTime_s = e.time_s;
  }
  result.integrator = integrator->stats();
  result.wallTime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  return result;
}

SimulationResult simulateThroughLastOutput(const Model& model, const SimulationDef& simulation, const State& initial,
                                           std::span<const double> outputTimes_s, const FrameSink& onFrame) {
  SimulationDef shortened = simulation;
  if (!outputTimes_s.empty()) shortened.duration_s = std::min(simulation.duration_s, outputTimes_s.back());
  return simulate(model, shortened, initial, outputTimes_s, onFrame);
}

}  // namespace buoysim
