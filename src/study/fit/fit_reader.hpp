// The fit file's reading (app/fit_file): the file through the one strict YAML reader
// (scene/yaml_file.hpp), then every problem with its keys and values logged at its file,
// line and column with the scene loader's machinery (did-you-mean for unknown keys), and
// reading on after each, so that one pass reports them all.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "scene/read_log.hpp"
#include "scene/scalar_parse.hpp"
#include "scene/scene_error.hpp"
#include "scene/suggest.hpp"
#include "scene/tree_reader.hpp"
#include "scene/yaml_file.hpp"

namespace buoysim::study {

using Words = std::span<const std::string_view>;

// The scene file's text, read as the scene loader reads it.
inline std::string readText(const std::string& path) { return readYamlFileText(path, kSceneFile); }

// Reads the fit file's YAML with every problem logged at its line and column, reading on
// after each, so that one pass reports them all.
class FitReader {
 public:
  FitReader(const std::string& path, ReadLog& log) : path_(path), source_(NodeSource::file(path)), log_(log) {}

  const std::string& path() const { return path_; }
  SourceLocation at(const YAML::Node& node) const { return source_.at(node.Mark()); }
  SourceLocation at(const YAML::Mark& mark) const { return source_.at(mark); }
  void error(const YAML::Node& node, std::string message) { log_.error(at(node), std::move(message)); }
  void error(const SourceLocation& where, std::string message) { log_.error(where, std::move(message)); }
  ReadLog& log() { return log_; }

  YAML::Node parse() { return readYamlFile(path_, kFitFile); }

  // Whether node is a mapping whose keys are all in known (each unknown key is logged,
  // with a suggestion when one is close). what names the place in messages.
  bool mapping(const YAML::Node& node, std::string_view what, Words known) {
    if (!node.IsMap()) {
      error(node, fmt::format("{}: expected a mapping, found {}", what, describeNode(node)));
      return false;
    }
    for (const auto& pair : node) {
      const std::string key = pair.first.IsScalar() ? pair.first.Scalar() : std::string();
      if (std::find(known.begin(), known.end(), key) != known.end()) continue;
      if (auto suggestion = closestMatch(key, known))
        error(pair.first, fmt::format("unknown key '{}' in {} (did you mean '{}'?)", key, what, *suggestion));
      else
        error(pair.first, fmt::format("unknown key '{}' in {} (expected one of: {})", key, what, joinWords(known)));
    }
    return true;
  }

  // Reads parent[key] into value; false when absent (logged if required) or malformed (logged).
  template <class T>
  bool read(const YAML::Node& parent, std::string_view key, std::string_view what, T& value, bool required) {
    const YAML::Node node = parent[std::string(key)];
    if (!node) {
      if (required) error(parent, fmt::format("missing required key '{}' in {}", key, what));
      return false;
    }
    if (auto problem = parseLeaf(node, value)) {
      error(node, fmt::format("{}.{}: {}", what, key, *problem));
      return false;
    }
    return true;
  }

  // One of words; its index, or nothing (logged).
  std::optional<std::size_t> word(const YAML::Node& parent, std::string_view key, std::string_view what, Words words,
                                  bool required) {
    const YAML::Node node = parent[std::string(key)];
    if (!node) {
      if (required) error(parent, fmt::format("missing required key '{}' in {}", key, what));
      return std::nullopt;
    }
    std::size_t index = 0;
    if (auto problem = parseWord(node, words, index)) {
      error(node, fmt::format("{}.{}: {}", what, key, *problem));
      return std::nullopt;
    }
    return index;
  }

  // root[key], a required non-empty list of the top level; nothing (logged) otherwise.
  std::optional<YAML::Node> nonEmptyList(const YAML::Node& root, std::string_view key) {
    const YAML::Node list = root[std::string(key)];
    if (!list) {
      error(root, fmt::format("missing required key '{}' at the top level", key));
      return std::nullopt;
    }
    if (!list.IsSequence() || list.size() == 0) {
      error(list, fmt::format("{}: expected a non-empty list, found {}", key, describeNode(list)));
      return std::nullopt;
    }
    return list;
  }

  // The key paths of a `set:` mapping (each once: the file's reader refuses a key given
  // twice), with the values written for them.
  std::vector<FitOverride> overrides(const YAML::Node& node, std::string_view what) {
    std::vector<FitOverride> entries;
    if (!node) return entries;
    if (!node.IsMap()) {
      error(node, fmt::format("{}: expected a mapping of key paths to values, found {}", what, describeNode(node)));
      return entries;
    }
    for (const auto& pair : node) {
      const std::string key = pair.first.IsScalar() ? pair.first.Scalar() : std::string();
      entries.push_back({key, pair.first.Mark(), pair.second});
    }
    return entries;
  }

 private:
  std::string path_;
  NodeSource source_;
  ReadLog& log_;
};

}  // namespace buoysim::study
