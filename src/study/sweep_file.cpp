#include "study/sweep_file.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <set>
#include <string_view>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "scene/read_log.hpp"
#include "scene/scalar_parse.hpp"
#include "scene/scene_loader.hpp"
#include "scene/scene_overrides.hpp"
#include "scene/scene_validation.hpp"
#include "scene/suggest.hpp"
#include "scene/tree_reader.hpp"
#include "study/sweep_grid.hpp"
#include "scene/yaml_file.hpp"

namespace buoysim::study {

namespace {

constexpr std::array<std::string_view, 5> kSweepKeys = {"name", "description", "scene", "set", "vary"};
constexpr std::size_t kMaxAxes = 2;

// A key path and the node written for it, with where the key was written.
struct KeyedNode {
  std::string keyPath;
  YAML::Mark keyMark;
  YAML::Node value;
};

std::vector<KeyedNode> entriesOfMapping(const YAML::Node& mapping, const std::string& what,
                                        const NodeSource& source, ReadLog& log) {
  std::vector<KeyedNode> entries;
  if (!mapping.IsMap()) {
    log.error(source.at(mapping.Mark()), fmt::format("{}: expected a mapping of key paths, found {}", what,
                                                     describeNode(mapping)));
    return entries;
  }
  for (const auto& pair : mapping) {
    if (!pair.first.IsScalar()) {
      log.error(source.at(pair.first.Mark()), fmt::format("{}: expected a key path, found {}", what,
                                                          describeNode(pair.first)));
      continue;
    }
    entries.push_back({pair.first.Scalar(), pair.first.Mark(), pair.second});
  }
  return entries;
}

std::string readString(const YAML::Node& root, std::string_view key, const NodeSource& source, ReadLog& log) {
  const YAML::Node node = root[std::string(key)];
  std::string value;
  if (!node) {
    log.error(source.at(root.Mark()), fmt::format("missing required key '{}' at the top level", key));
  } else if (auto problem = parseLeaf(node, value)) {
    log.error(source.at(node.Mark()), fmt::format("{}: {}", key, *problem));
  }
  return value;
}

void checkTopLevelKeys(const YAML::Node& root, const NodeSource& source, ReadLog& log) {
  for (const auto& pair : root) {
    const std::string key = pair.first.IsScalar() ? pair.first.Scalar() : std::string();
    if (std::find(kSweepKeys.begin(), kSweepKeys.end(), key) != kSweepKeys.end()) continue;
    if (auto suggestion = closestMatch(key, kSweepKeys))
      log.error(source.at(pair.first.Mark()),
                fmt::format("unknown key '{}' at the top level of a sweep (did you mean '{}'?)", key, *suggestion));
    else
      log.error(source.at(pair.first.Mark()), fmt::format("unknown key '{}' at the top level of a sweep "
                                                          "(expected one of: {})",
                                                          key, joinWords(kSweepKeys)));
  }
}

// The axes of `vary`: each a key path and a non-empty list of numbers. Entries that are
// no such list are logged and removed, so that entries[a] stays the entry of axes[a].
std::vector<SweepAxis> readAxes(std::vector<KeyedNode>& entries, const NodeSource& source, ReadLog& log) {
  if (entries.size() > kMaxAxes) {
    log.error(source.at(entries[kMaxAxes].keyMark), fmt::format("a sweep varies one or two key paths, not {}",
                                                                entries.size()));
    entries.resize(kMaxAxes);
  }
  std::erase_if(entries, [&](const KeyedNode& entry) {
    const bool list = entry.value.IsSequence() && entry.value.size() > 0;
    if (!list)
      log.error(source.at(entry.value.Mark()),
                fmt::format("vary.{}: expected a non-empty list of values, e.g. [0.5, 1.0], found {}", entry.keyPath,
                            describeNode(entry.value)));
    return !list;
  });
  std::vector<SweepAxis> axes;
  for (const KeyedNode& entry : entries) {
    SweepAxis axis{entry.keyPath, {}};
    for (const YAML::Node& item : entry.value) {
      double value = 0.0;
      if (auto problem = parseLeaf(item, value))
        log.error(source.at(item.Mark()), fmt::format("vary.{}: {}", entry.keyPath, *problem));
      axis.values.push_back(value);
    }
    axes.push_back(std::move(axis));
  }
  return axes;
}

std::string resolveScenePath(const std::string& sweepPath, const std::string& scene) {
  const std::filesystem::path given(scene);
  if (given.is_absolute()) return given.string();
  return (std::filesystem::path(sweepPath).parent_path() / given).lexically_normal().string();
}

}  // namespace

std::string unitOfKeyPath(const std::string& keyPath) {
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 9> kSuffixUnits = {{
      {"_m_s2", "m/s2"}, {"_m_s", "m/s"}, {"_kg_m3", "kg/m3"}, {"_kg_m", "kg/m"}, {"_N_m", "N/m"},
      {"_Ns", "N s"}, {"_kg", "kg"}, {"_m", "m"}, {"_s", "s"}}};
  for (const auto& [suffix, unit] : kSuffixUnits)
    if (keyPath.size() > suffix.size() && keyPath.ends_with(suffix)) return std::string(unit);
  if (keyPath.ends_with("_N")) return "N";
  return "-";
}

SweepDef loadSweep(const std::string& path, const std::vector<std::string>& sceneOverrides,
                   const std::string& scenePath) {
  const NodeSource source = NodeSource::file(path);
  const YAML::Node root = readYamlFile(path, kSweepFile);
  ReadLog log;
  checkTopLevelKeys(root, source, log);

  SweepDef sweep;
  sweep.path = path;
  sweep.name = readString(root, "name", source, log);
  const std::string scene = readString(root, "scene", source, log);
  std::vector<KeyedNode> setEntries;
  if (root["set"]) setEntries = entriesOfMapping(root["set"], "set", source, log);
  std::vector<KeyedNode> varyEntries;
  if (!root["vary"])
    log.error(source.at(root.Mark()), "missing required key 'vary' at the top level");
  else
    varyEntries = entriesOfMapping(root["vary"], "vary", source, log);
  sweep.axes = readAxes(varyEntries, source, log);
  // Without a scene there is nothing to check the key paths against; otherwise go on, so
  // that problems with the values and the key paths are reported together.
  if (scene.empty() || sweep.name.empty()) throw SceneError(log.sortedDiagnostics());

  sweep.scenePath = scenePath.empty() ? resolveScenePath(path, scene) : scenePath;
  if (!std::filesystem::is_regular_file(sweep.scenePath))
    failWith(source.at(root["scene"].Mark()), fmt::format("scene: no scene file at '{}'", sweep.scenePath));
  const LoadedScene base = loadSceneDetailed(sweep.scenePath, sceneOverrides);

  sweep.runs = sweepGrid(sweep.name, sweep.axes, [&](const std::vector<std::size_t>& positions,
                                                     const std::string& runName) {
    SceneDef runScene = base.scene;
    ReadLog runLog(base.origins);
    for (const KeyedNode& entry : setEntries)
      applyOverrideNode(entry.keyPath, entry.keyMark, entry.value, path, runScene, runLog);
    for (std::size_t a = 0; a < sweep.axes.size(); ++a)
      applyOverrideNode(varyEntries[a].keyPath, varyEntries[a].keyMark, varyEntries[a].value[positions[a]], path,
                        runScene, runLog);
    refuseKeysThatNoLongerApply(runScene, runLog, "the sweep's set and vary");
    runScene.name = runName;
    for (const DefIssue& issue : validateSceneDef(runScene))
      runLog.error(runLog.locate(issue.keyPath, path), fmt::format("{}: {}", issue.keyPath, issue.message));
    log.append(runLog);
    return runScene;
  });
  if (!log.empty()) {
    // Each run meets the same problems with `set` and the key paths, and a value that is
    // not a number is also refused by the scene's reader: report one problem per place.
    std::vector<Diagnostic> unique;
    std::set<std::string> seen;
    for (const Diagnostic& diagnostic : log.sortedDiagnostics()) {
      const SourceLocation& at = diagnostic.where;
      const std::string place = at.line > 0 ? fmt::format("{}:{}:{}", at.source, at.line, at.column) : diagnostic.format();
      if (seen.insert(place).second) unique.push_back(diagnostic);
    }
    throw SceneError(std::move(unique));
  }
  return sweep;
}

}  // namespace buoysim::study
