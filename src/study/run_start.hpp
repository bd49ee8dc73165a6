// The start of every dynamic run (simulate, run, render, figures, sweeps, fits; Python's
// simulate, render and sweep): the scene's Model and its static equilibrium, past the
// statics gate (study/statics_gate.hpp), so that every front end refuses alike.
#pragma once

#include <functional>

#include "core/model/model.hpp"
#include "core/statics/statics.hpp"
#include "scene/scene_def.hpp"

namespace buoysim::study {

// What a front end does with the statics before the gate: the command line prints them,
// also when the gate then refuses them.
using StaticsObserver = std::function<void(const SceneDef& scene, const Model& model, const StaticsResult& statics)>;

class RunStart {
 public:
  // Builds the Model, solves the statics, shows them to observe (when given), then throws
  // std::runtime_error with the gate's refusal if no dynamic run may start from them.
  // The scene must outlive this object.
  explicit RunStart(const SceneDef& runScene, const StaticsObserver& observe = {});
  RunStart(const RunStart&) = delete;
  RunStart& operator=(const RunStart&) = delete;

  const SceneDef& scene;
  const Model model;
  const StaticsResult statics;
};

}  // namespace buoysim::study
