#include "scene/tree_reader.hpp"

#include <algorithm>

#include "scene/suggest.hpp"

namespace buoysim {

std::vector<TreeReader::Entry> TreeReader::entriesOf(const YAML::Node& mapping, const std::string& path,
                                                     const std::vector<std::string_view>& known) {
  std::vector<Entry> entries;
  for (const auto& pair : mapping) {
    const YAML::Node& keyNode = pair.first;
    const SourceLocation at = source_.at(keyNode.Mark());
    if (!keyNode.IsScalar()) {
      log_.error(at, fmt::format("expected a key name {}, found {}", placeOf(path), describeNode(keyNode)));
      continue;
    }
    const std::string& key = keyNode.Scalar();
    if (std::find(known.begin(), known.end(), key) != known.end()) {
      entries.push_back({key, keyNode, pair.second});
      continue;
    }
    if (const std::string hint = decimalCommaHint(key); !hint.empty()) {
      // Not a misspelt key but a value cut in two: the section's values are not validated.
      log_.error(at, fmt::format("unknown key '{}' {}{}", key, placeOf(path), hint), path);
    } else if (auto suggestion = closestMatch(key, known)) {
      log_.error(at, fmt::format("unknown key '{}' {} (did you mean '{}'?)", key, placeOf(path), *suggestion));
    } else {
      log_.error(at, fmt::format("unknown key '{}' {} (expected one of: {})", key, placeOf(path), joinWords(known)));
    }
  }
  return entries;
}

const TreeReader::Entry* TreeReader::findEntry(const std::vector<Entry>& entries, std::string_view key) {
  const auto found = std::find_if(entries.begin(), entries.end(), [key](const Entry& e) { return e.key == key; });
  return found == entries.end() ? nullptr : &*found;
}

}  // namespace buoysim
