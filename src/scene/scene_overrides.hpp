// "--set key.path=value": changes one value of a scene already read, checked exactly as
// the file is. The path uses '.' between keys and [i] for list entries; the value is YAML:
//   waves.height_m=2   line.segments[0].damping_Ns=500   line.clumps=[]   waves={type: none}
// A leaf takes the value; a list is replaced whole; a section is updated key by key.
#pragma once

#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>

#include "scene/read_log.hpp"
#include "scene/scene_def.hpp"

namespace buoysim {

// Problems go to log, located at "--set <argument>".
void applyOverride(std::string_view argument, SceneDef& scene, ReadLog& log);

// The same for a key path and value written in another YAML file (a sweep file's
// `set:` and `vary:`): problems with the path are located at keyMark, problems with the
// value at the value's own line and column in sourcePath.
void applyOverrideNode(std::string_view keyPath, const YAML::Mark& keyMark, const YAML::Node& value,
                       const std::string& sourcePath, SceneDef& scene, ReadLog& log);

// After the overrides: every key the file (or an earlier --set) wrote must still apply to the
// scene they leave. `--set buoy.model=point` over a file's spar keys, or `--set
// anchor.type=fixed` over its sinker's mass, would otherwise drop those keys silently; each is
// refused at the line and column where it was written.
// `overrides` names them in the message ("the --set overrides", "the sweep's set and vary").
void refuseKeysThatNoLongerApply(const SceneDef& scene, ReadLog& log,
                                 std::string_view overrides = "the --set overrides");

}  // namespace buoysim
