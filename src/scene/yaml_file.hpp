// The one strict reader of the project's YAML files: scenes, sweep, fit and assessment files.
//
//   const YAML::Node root = readYamlFile("scenes/fig7_current.sweep.yaml", kSweepFile);
//
// A file is refused, with a SceneError at file:line:col, unless it is UTF-8 text without
// control characters, parses as YAML (a tab in an indentation is named as the cause),
// nests no deeper than yaml-cpp allows, holds exactly one document, whose top is a
// mapping, and gives no key twice in any mapping. What the keys mean is the caller's.
#pragma once

#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>

#include "scene/node_source.hpp"
#include "scene/scene_error.hpp"
#include "scene/yaml_documents.hpp"

namespace buoysim {

// How messages name a kind of file.
struct YamlFileKind {
  std::string_view noun;       // "scene file": "cannot open the scene file", "a scene file is UTF-8 text ..."
  std::string_view one;        // "a scene": "... 2 YAML documents; a scene is one", "a scene needs at least ..."
  std::string_view someKeys;   // "'name', 'line', ...": "expected a mapping of keys ('name', 'line', ...)"
  std::string_view leastKeys;  // "'name' and 'line'": what an empty file lacks
  bool keyPathKeys = false;    // its keys may be key paths ("line.segments[0].length_m"): a syntax error in
                               // {...} may come from an unquoted one
};

inline constexpr YamlFileKind kSceneFile{"scene file", "a scene", "'name', 'line', ...", "'name' and 'line'"};
inline constexpr YamlFileKind kSweepFile{"sweep file", "a sweep file", "'name', 'scene', 'vary', ...",
                                         "'name', 'scene' and 'vary'", true};
inline constexpr YamlFileKind kFitFile{"fit file", "a fit file", "'name', 'scene', 'parameters', 'cases', ...",
                                       "'name', 'scene', 'parameters' and 'cases'", true};
inline constexpr YamlFileKind kAssessmentFile{"assessment file", "an assessment file",
                                              "'name', 'scene', 'conditions', 'checks', ...",
                                              "'name', 'scene', 'design_life_years', 'conditions' and 'checks'", true};

// Refuses a file with one problem: the readers' single way out when they cannot go on.
[[noreturn]] void failWith(const SourceLocation& where, std::string message);

// "duplicate key 'height_m' in waves (first given at 3:3)", at the second; the first place
// only where the source has positions (a --set argument has none).
Diagnostic duplicateKeyDiagnostic(const DuplicateKey& duplicate, const NodeSource& source);

// The file's bytes; refuses a directory or a file that cannot be opened or read.
std::string readYamlFileText(const std::string& path, const YamlFileKind& kind);

// The top-level mapping of text, which stands for the file sourceName in messages.
YAML::Node parseYamlFile(const std::string& text, const std::string& sourceName, const YamlFileKind& kind);

// readYamlFileText, then parseYamlFile.
YAML::Node readYamlFile(const std::string& path, const YamlFileKind& kind);

}  // namespace buoysim
