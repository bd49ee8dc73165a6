// Physical and geometric consistency of the defs: everything a Model needs to be built and
// a run to make sense, checked once, before any physics runs. Each issue names the key path
// it concerns, found in the field tables (model_schema.hpp), so the scene loader can point
// at the offending line of the file.
#pragma once

#include <string>
#include <vector>

#include "core/model/model_def.hpp"

namespace buoysim {

// One problem found by validateModelDef: the key path it concerns
// (e.g. "line.segments[0].length_m") and what is wrong, in words.
struct DefIssue {
  std::string keyPath;
  std::string message;
  // Other key paths a cross-field check read (e.g. the depth, for "the line is too
  // short"): a loader that failed to read one of them skips the issue, which would
  // only describe the default left in its place.
  std::vector<std::string> dependsOn = {};
};

// Positive lengths, a rope long enough to reach the surface, clumps on the rope, a sea
// that does not break, ... Empty when the def can be built.
std::vector<DefIssue> validateModelDef(const ModelDef& def);
std::vector<DefIssue> validateSimulationDef(const SimulationDef& def);

}  // namespace buoysim
