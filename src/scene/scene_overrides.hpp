// "--set key.path=value": changes one value of a scene already read, checked exactly as
// the file is. The path uses '.' between keys and [i] for list entries; the value is YAML:
//   waves.height_m=2   line.segments[0].damping_Ns=500   line.clumps=[]   waves={type: none}
// A leaf takes the value; a list is replaced whole; a section is updated key by key.
#pragma once

#include <string_view>

#include "scene/read_log.hpp"
#include "scene/scene_def.hpp"

namespace buoysim {

// Problems go to log, located at "--set <argument>".
void applyOverride(std::string_view argument, SceneDef& scene, ReadLog& log);

}  // namespace buoysim
