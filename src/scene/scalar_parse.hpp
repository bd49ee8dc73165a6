// Strict reading of one YAML value into a def member. The whole text must be the value:
// no "1,5" read as 1, no "12abc" as 12, no "nan", no "yes" for true. A quoted scalar is a
// string, never a number or a boolean.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>

#include "scene/scene_schema.hpp"

namespace buoysim {

// Each returns nothing on success, otherwise what was expected and what was found
// ("expected a number, found '1,5' ..."). On failure the value is left as it was.
std::optional<std::string> parseLeaf(const YAML::Node& node, double& value);
std::optional<std::string> parseLeaf(const YAML::Node& node, int& value);
std::optional<std::string> parseLeaf(const YAML::Node& node, bool& value);
std::optional<std::string> parseLeaf(const YAML::Node& node, std::string& value);

// One of the allowed words; index receives its position in words.
std::optional<std::string> parseWord(const YAML::Node& node, std::span<const std::string_view> words,
                                     size_t& index);

template <SceneEnum E>
std::optional<std::string> parseLeaf(const YAML::Node& node, E& value) {
  const std::vector<std::string_view> words = enumWords<E>();
  size_t index = 0;
  if (auto problem = parseWord(node, words, index)) return problem;
  value = EnumValues<E>::values[index];
  return std::nullopt;
}

// What a node is, for the "found ..." half of a message: "'abc'", "a sequence", ...
std::string describeNode(const YAML::Node& node);

}  // namespace buoysim
