#include "scene/scene_loader.hpp"

#include <algorithm>
#include <utility>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "scene/read_log.hpp"
#include "scene/scene_overrides.hpp"
#include "scene/scene_validation.hpp"
#include "scene/tree_reader.hpp"
#include "scene/top_table_file.hpp"
#include "scene/wave_table_file.hpp"
#include "scene/yaml_file.hpp"

namespace buoysim {

namespace {

// The overrides, the adjustment and the validation of a scene read into log's care.
LoadedScene finish(SceneDef scene, const std::string& sourceName, const std::vector<std::string>& overrides,
                   const SceneAdjustment& adjust, ReadLog& log) {
  LoadedScene loaded;
  loaded.scene = std::move(scene);
  for (const std::string& argument : overrides) applyOverride(argument, loaded.scene, log);
  refuseKeysThatNoLongerApply(loaded.scene, log);
  if (adjust) adjust(loaded.scene, log.origins());
  readWaveTableFile(loaded.scene, sourceName, log);
  readTopTableFile(loaded.scene, sourceName, log);

  // A value that failed to read kept its default, which says nothing about the file: an
  // issue about it, or computed from it, would only describe that default.
  for (const DefIssue& issue : validateSceneDef(loaded.scene)) {
    if (log.failedAt(issue.keyPath) ||
        std::any_of(issue.dependsOn.begin(), issue.dependsOn.end(),
                    [&log](const std::string& input) { return log.failedAt(input); }))
      continue;
    log.error(log.locate(issue.keyPath, sourceName), fmt::format("{}: {}", issue.keyPath, issue.message));
  }
  if (!log.empty()) throw SceneError(log.sortedDiagnostics());
  loaded.origins = log.origins();
  return loaded;
}

}  // namespace

LoadedScene parseScene(const std::string& text, const std::string& sourceName,
                       const std::vector<std::string>& overrides, const SceneAdjustment& adjust) {
  const NodeSource source = NodeSource::file(sourceName);
  const YAML::Node root = parseYamlFile(text, sourceName, kSceneFile);
  ReadLog log;
  SceneDef scene;
  TreeReader(source, log).read(root, root.Mark(), scene, "");
  return finish(std::move(scene), sourceName, overrides, adjust, log);
}

SceneDef finishBuiltScene(SceneDef scene, const std::string& sourceName, const std::vector<std::string>& overrides) {
  ReadLog log;
  return finish(std::move(scene), sourceName, overrides, {}, log).scene;
}

LoadedScene loadSceneDetailed(const std::string& path, const std::vector<std::string>& overrides,
                              const SceneAdjustment& adjust) {
  return parseScene(readYamlFileText(path, kSceneFile), path, overrides, adjust);
}

SceneDef loadScene(const std::string& path, const std::vector<std::string>& overrides, const SceneAdjustment& adjust) {
  return loadSceneDetailed(path, overrides, adjust).scene;
}

}  // namespace buoysim
