// buoysim.Scene, buoysim.load, buoysim.SceneError and buoysim.statics.
#pragma once

#include <pybind11/pybind11.h>

#include <map>
#include <string>
#include <vector>

#include "scene/scene_def.hpp"

namespace buoysim::python {

// A loaded, validated scene and how it was loaded: the runs reload it from the file with
// the same overrides (and a duration, like --duration), so that they are the CLI's runs.
struct PyScene {
  std::string path;
  std::vector<std::string> overrides;  // "key.path=value", in order
  SceneDef scene;
};

// {"waves.height_m": 2, "simulation.integrator.method": "dopri5"} -> "key.path=value"
// strings, the values written as a scene file writes them (True -> true).
std::vector<std::string> overridesFrom(const pybind11::object& values);

// The json module's view of a nlohmann::json value (summary.json as a dict).
pybind11::object toPython(const std::string& jsonText);

void bindScene(pybind11::module_& module);

}  // namespace buoysim::python
