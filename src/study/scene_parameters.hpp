// Every parameter of a loaded scene after defaults, one row per leaf key path, walked from
// the field tables (scene/scene_schema.hpp) so that a new key appears without code here:
// the value as a scene file would write it, its unit, and where it came from.
#pragma once

#include <string>
#include <vector>

#include "scene/scene_loader.hpp"

namespace buoysim::study {

struct ParameterRow {
  std::string keyPath;  // "line.segments[0].length_m"
  std::string value;    // "80", "synthetic", "true", "[]" for an empty list
  std::string unit;     // "m", "-" dimensionless, "" for words, switches and text; "?" if unknown
  std::string origin;   // "scenes/paper.yaml:42:17", "--set waves.height_m=2", or "default"
  bool isDefault = false;
};

// In table order; keys that do not apply to a record (EA of a synthetic rope) are left out.
std::vector<ParameterRow> sceneParameters(const LoadedScene& loaded);

// The rows as aligned columns, a line each under a header: parameter, value, unit, from.
std::string parameterTable(const std::vector<ParameterRow>& rows);

}  // namespace buoysim::study
