#include "scene/key_path.hpp"

#include <cctype>
#include <charconv>

namespace buoysim {

namespace {

bool isKeyChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

}  // namespace

std::string childKey(std::string_view path, std::string_view key) {
  if (path.empty()) return std::string(key);
  std::string child(path);
  child += '.';
  child += key;
  return child;
}

std::string childIndex(std::string_view path, std::size_t index) {
  return std::string(path) + "[" + std::to_string(index) + "]";
}

std::string parentPath(std::string_view path) {
  const std::size_t cut = path.find_last_of(".[");
  return cut == std::string_view::npos ? std::string() : std::string(path.substr(0, cut));
}

bool pathsOverlap(std::string_view a, std::string_view b) {
  if (a.size() > b.size()) std::swap(a, b);
  if (!b.starts_with(a)) return false;
  return a.size() == b.size() || a.empty() || b[a.size()] == '.' || b[a.size()] == '[';
}

std::string placeOf(std::string_view path) {
  return path.empty() ? std::string("at the top level") : "in " + std::string(path);
}

std::optional<std::vector<PathStep>> parsePath(std::string_view text, std::string& problem) {
  std::vector<PathStep> steps;
  std::size_t at = 0;
  while (at < text.size() || steps.empty()) {
    if (!steps.empty() && text[at] == '[') {
      const std::size_t close = text.find(']', at);
      std::size_t index = 0;
      const char* first = text.data() + at + 1;
      const char* last = text.data() + (close == std::string_view::npos ? text.size() : close);
      const auto [end, error] = std::from_chars(first, last, index);
      if (close == std::string_view::npos || error != std::errc() || end != last || first == last) {
        problem = "expected an index like [0] at character " + std::to_string(at + 1);
        return std::nullopt;
      }
      steps.push_back({{}, index});
      at = close + 1;
      continue;
    }
    if (!steps.empty()) {
      if (text[at] != '.') {
        problem = "expected '.' or '[' at character " + std::to_string(at + 1);
        return std::nullopt;
      }
      ++at;
    }
    std::size_t end = at;
    while (end < text.size() && isKeyChar(text[end])) ++end;
    if (end == at) {
      problem = "expected a key at character " + std::to_string(at + 1);
      return std::nullopt;
    }
    steps.push_back({std::string(text.substr(at, end - at)), std::nullopt});
    at = end;
  }
  return steps;
}

}  // namespace buoysim
