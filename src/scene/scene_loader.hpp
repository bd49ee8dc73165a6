// Scene files: YAML in, a checked SceneDef out; and the scene as JSON for reports.
//
//   SceneDef scene = loadScene("scenes/paper.yaml", {"waves.height_m=2"});
//
// Every problem found is reported, each on its own line of SceneError::what():
//   scenes/paper.yaml:14:5: error: unknown key 'diamter' in line.segments[0] (did you mean 'diameter_m'?)
//   --set waves.heigth_m=2: error: unknown key 'heigth_m' in waves (did you mean 'height_m'?)
// The keys, their units and defaults are documented in scenes/README.md.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/scene_def.hpp"
#include "scene/scene_error.hpp"

namespace buoysim {

// Reads, applies the overrides ("key.path=value", in order) and validates; throws
// SceneError listing every problem. The file name appears in messages as given.
SceneDef loadScene(const std::string& path, const std::vector<std::string>& overrides = {});

// Where each key path's value was written: a file position or a --set argument. A leaf
// key path absent from it kept its default.
using ValueOrigins = std::map<std::string, SourceLocation, std::less<>>;

struct LoadedScene {
  SceneDef scene;
  ValueOrigins origins;
};

// loadScene, also telling where every value came from (`buoysim check`).
LoadedScene loadSceneDetailed(const std::string& path, const std::vector<std::string>& overrides = {});

// The same for scene text already in memory; sourceName stands for the file in messages.
LoadedScene parseScene(const std::string& text, const std::string& sourceName,
                       const std::vector<std::string>& overrides = {});

// Every parameter after defaults, under the same keys as the scene file (summary.json,
// `buoysim check`). Enum values are the words a scene file uses.
nlohmann::json sceneToJson(const SceneDef& scene);

}  // namespace buoysim
