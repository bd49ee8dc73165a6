// Reads the YAML documents of a text without YAML::LoadAll, which in yaml-cpp 0.7 loops
// for ever, allocating, on some malformed streams (one starting with ','): its parser keeps
// reporting a new empty document without consuming input (yaml-cpp issue #1040, fixed
// upstream in 0.8). Found by the fuzz target (tests/fuzz).
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

namespace buoysim {

struct YamlDocuments {
  YAML::Node first;  // null if the text holds no document
  int count = 0;     // documents up to the first empty one
};

// Throws YAML::Exception (with its mark) on a syntax error in any document.
YamlDocuments readYamlDocuments(const std::string& text);

}  // namespace buoysim
