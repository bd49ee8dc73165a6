#include "scene/tree_reader.hpp"

#include <algorithm>
#include <cctype>

#include "scene/suggest.hpp"

namespace buoysim {

namespace {

bool isDigits(std::string_view text) {
  return !text.empty() &&
         std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

}  // namespace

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
    if (isDigits(key)) {
      // "{depth_m: 1,5}" reads as depth_m: 1 and a key '5': a decimal comma in a flow mapping.
      log_.error(at, fmt::format("unknown key '{}' {} (inside {{...}} a ',' separates entries: write decimals "
                                 "with '.', e.g. 1.5)",
                                 key, placeOf(path)),
                 path);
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
