#include "python/py_scene.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include "core/model/model.hpp"
#include "core/statics/statics.hpp"
#include "python/numpy_views.hpp"
#include "scene/scene_loader.hpp"
#include "study/run_recorder.hpp"
#include "study/statics_gate.hpp"

namespace py = pybind11;

namespace buoysim::python {

namespace {

std::string overrideValue(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value)) return py::str(value).cast<std::string>();
  // repr() of a float round-trips exactly (0.1 -> "0.1", 1e-08 -> "1e-08").
  if (py::isinstance<py::float_>(value)) return py::repr(value).cast<std::string>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  throw py::type_error(fmt::format("set: expected a number, a bool or a string, found {}",
                                   py::repr(value).cast<std::string>()));
}

// The equilibrium as arrays and floats: node positions (X, Y, Z down; m), element tensions
// (N) and strains, and the numbers of statics.json.
struct PyStatics {
  Frame frame;
  py::object json;  // statics.json's "statics" block
};

}  // namespace

std::vector<std::string> overridesFrom(const py::object& values) {
  std::vector<std::string> overrides;
  if (values.is_none()) return overrides;
  if (!py::isinstance<py::dict>(values)) throw py::type_error("set: expected a dict {\"key.path\": value}");
  for (const auto& [key, value] : values.cast<py::dict>())
    overrides.push_back(py::str(key).cast<std::string>() + "=" + overrideValue(value));
  return overrides;
}

py::object toPython(const std::string& jsonText) { return py::module_::import("json").attr("loads")(jsonText); }

void bindScene(py::module_& module) {
  // SceneError(ValueError): the message is the CLI's "file:line:col: error: ..." (one line per
  // problem); file, line, column locate the first problem, diagnostics lists them all.
  static py::exception<SceneError> sceneError(module, "SceneError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const SceneError& e) {
      py::object instance = py::handle(sceneError.ptr())(e.what());
      py::list diagnostics;
      for (const Diagnostic& diagnostic : e.diagnostics())
        diagnostics.append(py::make_tuple(diagnostic.where.source, diagnostic.where.line, diagnostic.where.column,
                                          diagnostic.message));
      const SourceLocation first = e.diagnostics().empty() ? SourceLocation{} : e.diagnostics().front().where;
      instance.attr("file") = first.source;
      instance.attr("line") = first.line;
      instance.attr("column") = first.column;
      instance.attr("diagnostics") = diagnostics;
      PyErr_SetObject(sceneError.ptr(), instance.ptr());
    }
  });

  py::class_<PyScene>(module, "Scene", "A loaded, validated scene (buoysim.load)")
      .def_readonly("path", &PyScene::path, "the scene file as given")
      .def_readonly("overrides", &PyScene::overrides, "the set= values as key.path=value")
      .def_property_readonly("name", [](const PyScene& s) { return s.scene.name; })
      .def_property_readonly("elements", [](const PyScene& s) { return s.scene.model.line.elements; })
      .def_property_readonly("duration", [](const PyScene& s) { return s.scene.simulation.duration_s; },
                             "simulation.duration_s (s)")
      .def_property_readonly("output_dt", [](const PyScene& s) { return s.scene.simulation.output_dt_s; },
                             "simulation.output_dt_s (s)")
      .def_property_readonly("parameters", [](const PyScene& s) { return toPython(sceneToJson(s.scene).dump()); },
                             "every parameter after defaults, under the scene file's keys")
      .def("__repr__", [](const PyScene& s) { return fmt::format("<buoysim.Scene '{}' from {}>", s.scene.name, s.path); });

  module.def(
      "load",
      [](const std::string& path, const py::object& set) {
        PyScene scene{path, overridesFrom(set), {}};
        scene.scene = loadScene(path, scene.overrides);
        return scene;
      },
      py::arg("path"), py::kw_only(), py::arg("set") = py::none(),
      "Loads and validates a scene file exactly as the CLI does, with set={key.path: value} as --set; "
      "raises buoysim.SceneError");

  py::class_<PyStatics>(module, "Statics", "The static equilibrium (waves off, mean current); SI units, Z down")
      .def_property_readonly("node_positions", [](const PyStatics& s) { return nodePositions(s.frame); },
                             "(n_nodes, 3) X, Y, Z down in m; node 0 the buoy's bottom, the last the anchor")
      .def_property_readonly("element_tension",
                             [](const PyStatics& s) { return vectorArray(s.frame.elementTension_N); },
                             "(n_elements,) N; element e joins nodes e and e+1")
      .def_property_readonly("element_strain", [](const PyStatics& s) { return vectorArray(s.frame.elementStrain); })
      .def_property_readonly("top_tension", [](const PyStatics& s) { return s.frame.topTension_N(); }, "N")
      .def_property_readonly("anchor_tension", [](const PyStatics& s) { return s.frame.anchorTension_N(); }, "N")
      .def_property_readonly("buoy_draft", [](const PyStatics& s) { return s.frame.buoyDraft_m; }, "m")
      .def_property_readonly("buoy_offset", [](const PyStatics& s) -> py::object { return s.json["buoy_offset_m"]; },
                             "horizontal distance of the buoy from the anchor, m")
      .def_property_readonly("buoy_bearing_deg", [](const PyStatics& s) -> py::object { return s.json["buoy_bearing_deg"]; })
      .def_property_readonly("converged", [](const PyStatics& s) -> py::object { return s.json["converged"]; })
      .def_property_readonly("residual", [](const PyStatics& s) -> py::object { return s.json["residual_N"]; }, "N")
      .def_property_readonly("problem", [](const PyStatics& s) -> py::object { return s.json["problem"]; },
                             "why the line cannot carry it (dict), or None")
      .def_readonly("summary", &PyStatics::json, "statics.json's 'statics' block as a dict");

  module.def(
      "statics",
      [](const PyScene& scene) {
        PyStatics result;
        std::string json;
        {
          const py::gil_scoped_release released;
          const Model model(scene.scene.model);
          const StaticsResult statics = solveStatics(model);
          result.frame = statics.frame;
          json = study::staticsJson(model, statics).dump();
        }
        result.json = toPython(json);
        return result;
      },
      py::arg("scene"), "Solves the static equilibrium as `buoysim statics` does");
}

}  // namespace buoysim::python
