// Where the steps of a run go (issue 22, item 1): one run of a scene observed after every
// accepted step (SimulationHooks), then a breakdown of its integration: accepted and rejected
// steps, Newton iterations and Jacobians (IntegratorStats), a step-size histogram by decade,
// the steps over the run's time, and the events a slack line meets between two steps: an
// element going slack or taut, a node touching down on or lifting off the seabed, a node on the
// bed starting or stopping to slide faster than the friction velocity, a synthetic element
// passing between its virgin curve and a reload line (eq. 4-10), a buoy's draft reaching or
// leaving its clamps (out of the water, under it; eq. 26). For each kind, how many
// steps saw one, and the share of all steps taken within a few milliseconds of one beside the
// share of the run's time those windows cover: steps that crowd round the events cost the run.
#pragma once

#include "scene/scene_def.hpp"

namespace buoysim::bench {

void printStepProfile(const SceneDef& scene);

}  // namespace buoysim::bench
