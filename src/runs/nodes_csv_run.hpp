// A run of buoysim's own (or one converted to its format), re-rendered without simulating
// it again: nodes.csv as `simulate` and `run` write it (README, "Outputs"): a header
// `time, x_0, y_0, z_down_0, ..., x_n, y_n, z_down_n` (node 0 the buoy, node n the anchor;
// metres, Z down), a line of units, then one row per output time, times increasing. Columns
// `tension_e0 ... tension_e<n-1>` (N), when present, give the element tensions; otherwise
// they are replayed through the scene's tension laws (replayTensions).
#pragma once

#include <filesystem>
#include <vector>

#include "core/model/model.hpp"
#include "runs/external_run.hpp"

namespace buoysim {

// Reads the file for the scene (its line must have as many nodes as the file). Throws
// RunFileError at file:line:col.
ExternalRun readNodesCsvRun(const std::filesystem::path& nodesFile, const SceneDef& scene);

// Fills each frame's tensions, strains, buoy draft and surface elevation from its node
// positions as the dynamics would (eq. 3-14, 25): velocities by central differences
// between frames, the strain memory of the hysteresis (eq. 4-10) the largest strain of the
// frames so far. Between output times a strain peak can be missed, so tensions are those of
// the run to within that sampling.
void replayTensions(const Model& model, std::vector<Frame>& frames);

}  // namespace buoysim
