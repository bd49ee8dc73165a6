#include "study/run_start.hpp"

#include "study/statics_gate.hpp"

namespace buoysim::study {

RunStart::RunStart(const SceneDef& runScene, const StaticsObserver& observe)
    : scene(runScene), model(runScene.model), statics(solveStatics(model)) {
  if (observe) observe(scene, model, statics);
  requireStartableStatics(model, statics);
}

}  // namespace buoysim::study
