#include "scene/scene_loader.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <utility>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include "scene/read_log.hpp"
#include "scene/scene_overrides.hpp"
#include "scene/scene_validation.hpp"
#include "scene/tree_reader.hpp"
#include "scene/utf8.hpp"
#include "scene/top_table_file.hpp"
#include "scene/wave_table_file.hpp"
#include "scene/yaml_documents.hpp"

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

// YAML is text; a byte that is not (a control character, broken UTF-8) means a binary or
// corrupted file, which is better said plainly than as the YAML parser's confusion.
void checkIsText(const std::string& text, const NodeSource& source) {
  int line = 1, column = 1;
  for (std::size_t at = 0; at < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[at]);
    const std::size_t length = utf8SequenceLength(text, at);
    const bool control = (c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F;
    if (length == 0 || control)
      failWith({source.name(), line, column},
               fmt::format("byte 0x{:02x} is not text: a scene file is UTF-8 text without control characters", c));
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    at += length;
  }
}

// yaml-cpp says only "illegal map value" or the like when a tab indents a line.
std::string tabHint(const std::string& text, const YAML::Mark& mark) {
  if (mark.is_null()) return "";
  std::size_t begin = 0;
  for (int line = 0; line < mark.line && begin != std::string::npos; ++line) {
    begin = text.find('\n', begin);
    if (begin != std::string::npos) ++begin;
  }
  if (begin == std::string::npos) return "";
  const std::size_t indentEnd = text.find_first_not_of(" \t", begin);
  const std::string_view indent(text.data() + begin, (indentEnd == std::string::npos ? text.size() : indentEnd) - begin);
  return indent.find('\t') == std::string_view::npos ? "" : " (a tab indents this line: YAML indents with spaces only)";
}

// The 1-based line and column of the first character that is not blank, a comment or a
// document marker: what a file that parsed to nothing nonetheless holds.
std::optional<std::pair<int, int>> firstContent(const std::string& text) {
  std::istringstream lines(text);
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    const std::size_t at = line.find_first_not_of(" \t\r");
    if (at == std::string::npos || line[at] == '#' || line.starts_with("---") || line.starts_with("...")) continue;
    return std::pair{number, static_cast<int>(at) + 1};
  }
  return std::nullopt;
}

// The file's single YAML document; syntax errors at yaml-cpp's position.
YAML::Node parseDocument(const std::string& text, const NodeSource& source) {
  checkIsText(text, source);
  YamlDocuments documents;
  try {
    documents = readYamlDocuments(text);
  } catch (const YAML::DeepRecursion& error) {
    failWith(source.at(error.mark),
             fmt::format("invalid YAML: nested deeper than {} levels", error.depth() - 1));
  } catch (const YAML::Exception& error) {
    failWith(source.at(error.mark), fmt::format("invalid YAML: {}{}", error.msg, tabHint(text, error.mark)));
  }
  if (documents.count == 0 || documents.first.IsNull()) {
    if (const auto content = firstContent(text))
      failWith({source.name(), content->first, content->second},
               "invalid YAML: no value can be read here (a stray ',', ']' or '}'?)");
    failWith({source.name()}, "the file is empty; a scene needs at least 'name' and 'line'");
  }
  if (documents.count > 1)
    failWith({source.name()}, fmt::format("the file holds {} YAML documents; a scene is one", documents.count));
  if (!documents.first.IsMap())
    failWith(source.at(documents.first.Mark()),
             fmt::format("expected a mapping of keys ('name', 'line', ...), found {}", describeNode(documents.first)));
  return documents.first;
}

}  // namespace

namespace {

// The overrides, the adjustment and the validation of a scene read into log's care.
LoadedScene finish(SceneDef scene, const std::string& sourceName, const std::vector<std::string>& overrides,
                   const SceneAdjustment& adjust, ReadLog& log) {
  LoadedScene loaded;
  loaded.scene = std::move(scene);
  for (const std::string& argument : overrides) applyOverride(argument, loaded.scene, log);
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
  const YAML::Node root = parseDocument(text, source);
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
  return parseScene(readSceneText(path), path, overrides, adjust);
}

SceneDef loadScene(const std::string& path, const std::vector<std::string>& overrides, const SceneAdjustment& adjust) {
  return loadSceneDetailed(path, overrides, adjust).scene;
}

}  // namespace buoysim
