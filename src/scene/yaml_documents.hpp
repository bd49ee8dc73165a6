// Reads the YAML documents of a text without YAML::LoadAll, which in yaml-cpp 0.7 loops
// for ever, allocating, on some malformed streams (one starting with ','): its parser keeps
// reporting a new empty document without consuming input (yaml-cpp issue #1040, fixed
// upstream in 0.8). Found by the fuzz target (tests/fuzz).
//
// The same pass over the parser's events finds the keys given twice in a mapping, which
// yaml-cpp accepts silently (a lookup then finds the first, an iteration both), although
// YAML says the keys of a mapping are unique.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace buoysim {

// A key written again in the same mapping.
struct DuplicateKey {
  std::string key;
  std::string mappingPath;  // the mapping's key path, e.g. "line.segments[0]"; "" (or rootPath) at the top
  YAML::Mark mark;          // where it is written again
  YAML::Mark firstMark;     // where it was first written
};

struct YamlDocuments {
  YAML::Node first;                        // null if the text holds no document
  int count = 0;                           // documents up to the first empty one
  std::vector<DuplicateKey> duplicateKeys;  // in the first document, in the order written
};

// Throws YAML::Exception (with its mark) on a syntax error in any document. rootPath is
// the key path the first document stands for (a --set value's), the start of the
// duplicates' mapping paths.
YamlDocuments readYamlDocuments(const std::string& text, std::string_view rootPath = {});

}  // namespace buoysim
