// Key paths name a value in a scene: "waves.height_m", "line.segments[0].damping_Ns".
// The same paths appear in messages, in validation issues and in --set arguments.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace buoysim {

// One step of a path: a key of a mapping, or an index into a sequence.
struct PathStep {
  std::string key;                   // empty for an index step
  std::optional<std::size_t> index;  // set for an index step
};

std::string childKey(std::string_view path, std::string_view key);    // "waves", "height_m" -> "waves.height_m"
std::string childIndex(std::string_view path, std::size_t index);     // "line.segments", 0 -> "line.segments[0]"
std::string parentPath(std::string_view path);                        // one step up; "" above the top

// Whether one path contains the other (or they are equal): "line" and "line.segments[0]".
bool pathsOverlap(std::string_view a, std::string_view b);

// "in waves", or "at the top level" for the empty path: where a key was looked for.
std::string placeOf(std::string_view path);

// Splits "line.segments[0].damping_Ns" into steps. Keys are letters, digits and '_'.
// On a malformed path, returns nothing and says why in problem.
std::optional<std::vector<PathStep>> parsePath(std::string_view text, std::string& problem);

}  // namespace buoysim
