#include "scene/scene_loader.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "scene/read_log.hpp"
#include "scene/scene_overrides.hpp"
#include "scene/scene_validation.hpp"
#include "scene/tree_reader.hpp"

namespace buoysim {

namespace {

[[noreturn]] void failWith(const SourceLocation& where, std::string message) {
  throw SceneError({Diagnostic{where, std::move(message)}});
}

std::string readSceneText(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) failWith({path}, "this is a directory, not a scene file");
  std::ifstream file(path, std::ios::binary);
  if (!file) failWith({path}, fmt::format("cannot open the scene file: {}", std::strerror(errno)));
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) failWith({path}, fmt::format("cannot read the scene file: {}", std::strerror(errno)));
  return text.str();
}

// The file's single YAML document; syntax errors at yaml-cpp's position.
YAML::Node parseDocument(const std::string& text, const NodeSource& source) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& error) {
    failWith(source.at(error.mark), fmt::format("invalid YAML: {}", error.msg));
  }
  if (documents.empty() || documents.front().IsNull())
    failWith({source.name()}, "the file is empty; a scene needs at least 'name' and 'line'");
  if (documents.size() > 1)
    failWith({source.name()}, fmt::format("the file holds {} YAML documents; a scene is one", documents.size()));
  if (!documents.front().IsMap())
    failWith(source.at(documents.front().Mark()),
             fmt::format("expected a mapping of keys ('name', 'line', ...), found {}", describeNode(documents.front())));
  return documents.front();
}

}  // namespace

SceneDef loadScene(const std::string& path, const std::vector<std::string>& overrides) {
  const NodeSource source = NodeSource::file(path);
  const YAML::Node root = parseDocument(readSceneText(path), source);

  ReadLog log;
  SceneDef scene;
  TreeReader(source, log).read(root, root.Mark(), scene, "");
  for (const std::string& argument : overrides) applyOverride(argument, scene, log);

  // A value that failed to read kept its default, which says nothing about the file: an
  // issue about it, or computed from it, would only describe that default.
  for (const DefIssue& issue : validateSceneDef(scene)) {
    if (log.failedAt(issue.keyPath) ||
        std::any_of(issue.dependsOn.begin(), issue.dependsOn.end(),
                    [&log](const std::string& input) { return log.failedAt(input); }))
      continue;
    log.error(log.locate(issue.keyPath, path), fmt::format("{}: {}", issue.keyPath, issue.message));
  }
  if (!log.empty()) throw SceneError(log.sortedDiagnostics());
  return scene;
}

}  // namespace buoysim
