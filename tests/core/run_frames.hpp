// One run of a model from its static equilibrium, every output frame kept: the core tests'
// common way to look at a simulation (the statics must converge, the run must complete).
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "core/simulation.hpp"
#include "core/statics/statics.hpp"

namespace buoysim::testing {

inline std::vector<Frame> framesFromStatics(const Model& model, const SimulationDef& simulation) {
  const StaticsResult statics = solveStatics(model);
  EXPECT_TRUE(statics.converged) << statics.residual_N;
  std::vector<Frame> frames;
  const SimulationResult result = simulate(model, simulation, statics.state, outputGrid(simulation), [&](const Frame& f) {
    frames.push_back(f);
    return true;
  });
  EXPECT_EQ(result.status, RunStatus::Completed) << result.failure;
  return frames;
}

}  // namespace buoysim::testing
