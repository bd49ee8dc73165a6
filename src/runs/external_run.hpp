// A run made elsewhere (or earlier), to be drawn by the renderer: the scene it is drawn in
// (water, waves for the surface, the line's geometry) and its frames in buoysim's
// convention (node 0 = the top ... node n = the anchor, X and Y horizontal, Z down), in
// increasing time.
#pragma once

#include <string>
#include <vector>

#include "core/frame.hpp"
#include "scene/scene_def.hpp"

namespace buoysim {

enum class TopKind {
  Buoy,      // buoysim's buoy (its own runs)
  Fairlead,  // a point whose motion was prescribed (MoorDyn's coupled point): drawn as a marker
};

struct ExternalRun {
  SceneDef scene;
  TopKind top = TopKind::Buoy;
  std::vector<Frame> frames;
  std::string source;  // what it was read from, for the summary
};

// The frame at time t_s by linear interpolation of the positions, tensions and strains of
// the recorded frames around it (the ends are held). Throws std::invalid_argument without
// frames.
Frame frameAt(const std::vector<Frame>& frames, double t_s);

}  // namespace buoysim
