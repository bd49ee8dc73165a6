// A MoorDyn v2 run as an ExternalRun: the line output file `<base>_Line<ID>.out` (node
// positions, flag p, required; segment tensions, flag t, and strains, flag s, when written)
// with the input file it was run from (water depth and density, the line's type and ends).
//
// The format (written by MoorDyn's Line::initialize and Line::Output): a line of column names
// (`Time`, then `Node<i>px`, ..., `Seg<k>Te`, ...), a line of units when WriteUnits is 1 (the
// default), then one row per output time; times increase but are not evenly spaced. Node 0
// is end A, segment k joins nodes k-1 and k. MoorDyn's z is up from the still water.
//
// Converted to buoysim's frame: the end at a Fixed point is the anchor (node n), the other
// end the top (node 0); Z = -z; X and Y measured from the anchor. Without tensions in the
// file, each segment's is EA max(strain, 0) from the positions (MoorDyn's own Te, which
// excludes internal damping). Anything else in the file's place — another file, a line
// the input does not have, a row cut short — is a RunFileError at file:line:col.
#pragma once

#include <filesystem>

#include "runs/external_run.hpp"
#include "runs/moordyn_input.hpp"

namespace buoysim {

ExternalRun readMoorDynRun(const std::filesystem::path& inputFile, const std::filesystem::path& lineOutputFile);

// The scene a MoorDyn system is drawn in: its water, no waves, its steady current (the
// profile beside the input, when Currents is on) and its line as one linear segment of
// NumSegs elements; the video covers the whole run (duration_s).
SceneDef sceneOfMoorDynLine(const MoorDynInput& input, const MoorDynLine& line, double duration_s);

}  // namespace buoysim
