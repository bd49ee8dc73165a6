#include "study/fit/fitted_scene.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "scene/key_path.hpp"
#include "scene/yaml_documents.hpp"

namespace buoysim::study {

std::optional<ScalarSpan> findScalar(const std::string& text, const std::string& keyPath) {
  std::string problem;
  const auto steps = parsePath(keyPath, problem);
  if (!steps) return std::nullopt;
  YAML::Node node;
  try {
    node = readYamlDocuments(text).first;
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
  for (const PathStep& step : *steps) {
    if (!node) return std::nullopt;
    if (step.index) {
      if (!node.IsSequence() || *step.index >= node.size()) return std::nullopt;
      node = node[*step.index];
    } else {
      if (!node.IsMap() || !node[step.key]) return std::nullopt;
      node = node[step.key];
    }
  }
  if (!node || !node.IsScalar() || node.Mark().pos < 0) return std::nullopt;
  // A plain scalar (a number, a word) ends at the line's end, a comment or flow punctuation.
  const auto begin = static_cast<std::size_t>(node.Mark().pos);
  std::size_t end = begin;
  while (end < text.size() && text[end] != '\n' && text[end] != ',' && text[end] != '}' && text[end] != ']' &&
         text[end] != '#')
    ++end;
  while (end > begin && (text[end - 1] == ' ' || text[end - 1] == '\t' || text[end - 1] == '\r')) --end;
  if (end == begin) return std::nullopt;
  return ScalarSpan{begin, end};
}

std::string rewriteScalars(const std::string& text, const std::vector<std::pair<std::string, std::string>>& values,
                           const std::vector<std::string>& header) {
  std::vector<std::pair<ScalarSpan, std::string>> edits;
  for (const auto& [keyPath, value] : values) {
    const auto span = findScalar(text, keyPath);
    if (!span) throw std::runtime_error(fmt::format("the scene file does not write '{}': no place for its value", keyPath));
    edits.emplace_back(*span, value);
  }
  // From the end, so that earlier positions stay valid.
  std::sort(edits.begin(), edits.end(), [](const auto& a, const auto& b) { return a.first.begin > b.first.begin; });
  std::string result = text;
  for (const auto& [span, value] : edits) result.replace(span.begin, span.end - span.begin, value);
  std::string comments;
  for (const std::string& line : header) comments += line.empty() ? "#\n" : "# " + line + "\n";
  return comments + result;
}

}  // namespace buoysim::study
