// Where the line's nodes must fall, from its segments and clumps.
#pragma once

#include <vector>

#include "core/model/model_def.hpp"

namespace buoysim {

// Arc lengths from the buoy (unstretched) where a node must fall: the buoy, every segment
// joint, every clump and the anchor, sorted, with points closer than 1e-9 of the line merged.
std::vector<double> lineBreakpoints_m(const LineDef& line);

}  // namespace buoysim
