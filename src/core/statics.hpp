// Static equilibrium in the mean current, waves off: the start of every dynamic run.
#pragma once

#include "frame.hpp"
#include "model.hpp"
#include "state.hpp"

namespace buoysim {

struct StaticsSettings {
  double forceTolerance_N = 1e-6;  // converged when the largest net nodal force is below this
  int maxIterations = 2000;
};

struct StaticsResult {
  bool converged = false;
  int iterations = 0;
  double residual_N = 0.0;  // largest net force on any free node at the end
  State state;              // zero velocities; maxStrain = the static strains (first loading)
  Frame frame;              // the equilibrium profile and tensions
};

// Solves on the virgin (first-loading) curve, then sets each element's strain memory to its
// static strain. Robust for slack and folded buoyant lines (pseudo-transient continuation).
StaticsResult solveStatics(const Model& model, const StaticsSettings& settings = {});

}  // namespace buoysim
