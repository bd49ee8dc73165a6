// fitted.yaml: the fit's base scene file as written — its comments and layout kept — with
// the identified values written over the old ones in place and a comment above saying
// where they came from.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scene/scene_error.hpp"

namespace buoysim::study {

// Where the value of a key path is written in a scene file's text: the scalar's first
// character and one past its last, or nothing when the file does not write it.
struct ScalarSpan {
  std::size_t begin = 0;
  std::size_t end = 0;
};
std::optional<ScalarSpan> findScalar(const std::string& text, const std::string& keyPath);

// The text with each key path's value replaced (values written with 6 significant
// digits) and header prepended (each of its lines as a comment). Throws std::runtime_error
// naming a key path the text does not write.
std::string rewriteScalars(const std::string& text, const std::vector<std::pair<std::string, std::string>>& values,
                           const std::vector<std::string>& header);

}  // namespace buoysim::study
