#include "scene/scalar_parse.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

#include <fmt/format.h>

#include "scene/suggest.hpp"

namespace buoysim {

namespace {

// yaml-cpp tags a plain (unquoted, untagged) scalar "?"; quoted ones get "!".
bool isPlainScalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() == "?"; }

// YAML and C spellings of infinities and NaN (from_chars would accept some of them).
bool isNonFiniteWord(std::string_view text) {
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) text.remove_prefix(1);
  if (text.starts_with('.')) text.remove_prefix(1);
  std::string lowered(text);
  std::transform(lowered.begin(), lowered.end(), lowered.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lowered == "inf" || lowered == "infinity" || lowered == "nan";
}

// from_chars takes no leading '+', which YAML allows before a digit or a point.
const char* skipPlusSign(const std::string& text) {
  const bool plus = text.size() > 1 && text[0] == '+' &&
                    (std::isdigit(static_cast<unsigned char>(text[1])) || text[1] == '.');
  return text.data() + (plus ? 1 : 0);
}

// Why text is not a number of the expected kind, as a hint appended to the message.
std::string numberHint(std::string_view text, std::errc error) {
  if (error == std::errc::result_out_of_range) return " (out of range)";
  if (text.find(',') != std::string_view::npos) return " (the decimal separator is '.')";
  return "";
}

// Only a plain scalar can be a number; says what was found otherwise.
std::optional<std::string> requirePlain(const YAML::Node& node, std::string_view expected) {
  if (isPlainScalar(node)) return std::nullopt;
  if (node.IsScalar())
    return fmt::format("expected {}, found {} (write it without quotes)", expected, describeNode(node));
  return fmt::format("expected {}, found {}", expected, describeNode(node));
}

}  // namespace

std::string describeNode(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "an empty value";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Scalar:
      if (isPlainScalar(node)) return fmt::format("'{}'", node.Scalar());
      return fmt::format("the quoted string '{}'", node.Scalar());
    case YAML::NodeType::Undefined: break;
  }
  return "nothing";
}

std::optional<std::string> parseLeaf(const YAML::Node& node, double& value) {
  if (auto problem = requirePlain(node, "a number")) return problem;
  const std::string& text = node.Scalar();
  if (isNonFiniteWord(text)) return fmt::format("expected a finite number, found '{}'", text);
  const char* first = skipPlusSign(text);
  const char* last = text.data() + text.size();
  double parsed = 0.0;
  const auto [end, error] = std::from_chars(first, last, parsed);
  if (error != std::errc() || end != last || first == last)
    return fmt::format("expected a number, found '{}'{}", text, numberHint(text, error));
  value = parsed;
  return std::nullopt;
}

std::optional<std::string> parseLeaf(const YAML::Node& node, int& value) {
  if (auto problem = requirePlain(node, "an integer")) return problem;
  const std::string& text = node.Scalar();
  const char* first = skipPlusSign(text);
  const char* last = text.data() + text.size();
  int parsed = 0;
  const auto [end, error] = std::from_chars(first, last, parsed);
  if (error != std::errc() || end != last || first == last)
    return fmt::format("expected an integer, found '{}'{}", text, numberHint(text, error));
  value = parsed;
  return std::nullopt;
}

std::optional<std::string> parseLeaf(const YAML::Node& node, bool& value) {
  if (auto problem = requirePlain(node, "true or false")) return problem;
  const std::string& text = node.Scalar();
  if (text != "true" && text != "false") return fmt::format("expected true or false, found '{}'", text);
  value = text == "true";
  return std::nullopt;
}

std::optional<std::string> parseLeaf(const YAML::Node& node, std::string& value) {
  if (!node.IsScalar()) return fmt::format("expected a string, found {}", describeNode(node));
  value = node.Scalar();
  return std::nullopt;
}

std::optional<std::string> parseWord(const YAML::Node& node, std::span<const std::string_view> words,
                                     size_t& index) {
  const std::string allowed = joinWords(words);
  if (!node.IsScalar())
    return fmt::format("expected one of {}, found {}", allowed, describeNode(node));
  const std::string& text = node.Scalar();
  const auto match = std::find(words.begin(), words.end(), text);
  if (match != words.end()) {
    index = static_cast<size_t>(match - words.begin());
    return std::nullopt;
  }
  std::string message = fmt::format("expected one of {}, found '{}'", allowed, text);
  if (auto suggestion = closestMatch(text, words)) message += fmt::format(" (did you mean '{}'?)", *suggestion);
  return message;
}

}  // namespace buoysim
