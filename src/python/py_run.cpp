#include "python/py_run.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <filesystem>
#include <optional>

#include "console/progress_bar.hpp"
#include "core/simulation.hpp"
#include "python/numpy_views.hpp"
#include "python/python_interrupt.hpp"
#include "study/output_folder.hpp"
#include "study/recorded_run.hpp"
#include "study/run_duration.hpp"
#include "study/run_start.hpp"

namespace py = pybind11;

namespace buoysim::python {

namespace {

bool prescribedTop(const PyRun& run) { return run.scene.scene.model.top.type == TopType::Prescribed; }
bool hasSinker(const PyRun& run) { return run.scene.scene.model.anchor.type == AnchorType::Sinker; }

void flatten(PyRun& run) {
  for (const Frame& frame : run.frames) {
    run.time_s.push_back(frame.time_s);
    for (int i = 0; i < frame.nodeCount(); ++i) {
      run.nodes_m.push_back(frame.nodeX_m[i]);
      run.nodes_m.push_back(frame.nodeY_m[i]);
      run.nodes_m.push_back(frame.nodeZ_m[i]);
    }
    run.topTension_N.push_back(frame.topTension_N());
    run.anchorTension_N.push_back(frame.anchorTension_N());
    run.buoyDraft_m.push_back(frame.buoyDraft_m);
    run.surfaceElevation_m.push_back(frame.surfaceElevation_m);
    if (prescribedTop(run))
      run.fairleadForce_N.insert(run.fairleadForce_N.end(), frame.fairleadForce_N.begin(),
                                 frame.fairleadForce_N.end());
    if (hasSinker(run)) {
      run.sinkerDragDistance_m.push_back(frame.sinkerDragDistance_m);
      run.sinkerBedForce_N.push_back(frame.sinkerBedForce_N);
    }
    if (run.scene.scene.simulation.element_tensions)
      run.elementTension_N.insert(run.elementTension_N.end(), frame.elementTension_N.begin(),
                                  frame.elementTension_N.end());
  }
}

py::ssize_t timeCount(const PyRun& run) { return static_cast<py::ssize_t>(run.time_s.size()); }
py::ssize_t nodeCount(const PyRun& run) { return run.scene.scene.model.line.elements + 1; }

// One value per output time, shared with numpy.
py::array_t<double> series(const py::object& self, std::vector<double> PyRun::*member) {
  const PyRun& run = self.cast<const PyRun&>();
  return sharedArray(run.*member, {timeCount(run)}, self);
}

// The columns of timeseries.csv.
py::dict timeseriesColumns(const py::object& self) {
  const PyRun& run = self.cast<const PyRun&>();
  py::dict columns;
  const py::ssize_t n = timeCount(run), nodes = nodeCount(run);
  const py::array_t<double> positions = sharedArray(run.nodes_m, {n, nodes, 3}, self);
  const auto column = [&](const std::vector<double>& values) { return sharedArray(values, {n}, self); };
  // As timeseries.csv: the top is the buoy (with its draft) or a prescribed top's fairlead.
  const bool fairlead = prescribedTop(run);
  const std::string top = fairlead ? "fairlead" : "buoy";
  py::object topNode = positions[py::make_tuple(py::slice(0, n, 1), 0)];
  columns["time"] = column(run.time_s);
  columns[py::str(top + "_x")] = topNode[py::make_tuple(py::slice(0, n, 1), 0)];
  columns[py::str(top + "_y")] = topNode[py::make_tuple(py::slice(0, n, 1), 1)];
  columns[py::str(top + "_z_down")] = topNode[py::make_tuple(py::slice(0, n, 1), 2)];
  if (!fairlead) columns["buoy_draft"] = column(run.buoyDraft_m);
  columns["surface_elevation"] = column(run.surfaceElevation_m);
  columns["top_tension"] = column(run.topTension_N);
  columns["anchor_tension"] = column(run.anchorTension_N);
  if (fairlead) {
    const py::array_t<double> force = sharedArray(run.fairleadForce_N, {n, 3}, self);
    columns["fairlead_fx"] = force[py::make_tuple(py::slice(0, n, 1), 0)];
    columns["fairlead_fy"] = force[py::make_tuple(py::slice(0, n, 1), 1)];
    columns["fairlead_fz_down"] = force[py::make_tuple(py::slice(0, n, 1), 2)];
  }
  if (hasSinker(run)) {  // the line's last node, and its drag and bed force
    py::object sinkerNode = positions[py::make_tuple(py::slice(0, n, 1), nodes - 1)];
    columns["sinker_x"] = sinkerNode[py::make_tuple(py::slice(0, n, 1), 0)];
    columns["sinker_y"] = sinkerNode[py::make_tuple(py::slice(0, n, 1), 1)];
    columns["sinker_z_down"] = sinkerNode[py::make_tuple(py::slice(0, n, 1), 2)];
    columns["sinker_drag_distance"] = column(run.sinkerDragDistance_m);
    columns["sinker_bed_force"] = column(run.sinkerBedForce_N);
  }
  if (!run.elementTension_N.empty()) {
    const py::array_t<double> tensions = sharedArray(run.elementTension_N, {n, nodes - 1}, self);
    for (py::ssize_t e = 0; e + 1 < nodes; ++e)
      columns[py::str(fmt::format("tension_e{}", e))] = tensions[py::make_tuple(py::slice(0, n, 1), e)];
  }
  return columns;
}

py::object toPandas(const py::object& self) {
  py::module_ pandas;
  try {
    pandas = py::module_::import("pandas");
  } catch (py::error_already_set& error) {
    if (!error.matches(PyExc_ImportError)) throw;
    throw py::import_error("Run.to_pandas() needs pandas, which is not installed "
                           "(Debian: apt-get install python3-pandas; in a virtual environment: pip install pandas)");
  }
  return pandas.attr("DataFrame")(timeseriesColumns(self));
}

PyRun simulateScene(const PyScene& given, double duration_s, std::optional<bool> elementTensions,
                    const std::optional<std::string>& outputDir, bool force, bool progress) {
  PyRun run;
  run.scene.path = given.path;
  run.scene.overrides = given.overrides;
  if (elementTensions)
    run.scene.overrides.push_back(fmt::format("simulation.element_tensions={}", *elementTensions ? "true" : "false"));
  study::RunScene loaded = study::loadSceneForDuration(run.scene.path, run.scene.overrides, duration_s, false);
  run.scene.scene = loaded.scene;
  const SceneDef& scene = run.scene.scene;
  const std::filesystem::path directory = outputDir ? std::filesystem::path(*outputDir) : std::filesystem::path();
  PythonInterrupt interrupt;
  console::ProgressBar progressBar;
  study::RecordedRun recorded;
  {
    const py::gil_scoped_release released;
    if (!directory.empty()) study::claimOutputDir(directory, force);
    const study::RunStart start(scene);
    const std::vector<study::FrameConsumer> keep{study::onOutputGrid(scene, [&run](const Frame& frame) {
      run.frames.push_back(frame);
      return true;
    })};
    recorded = study::recordRun(start, run.scene.path, directory, keep,
                                interrupt.runControl(progress ? &progressBar : nullptr), loaded.adjustments);
    flatten(run);
  }
  interrupt.rethrowIfRaised();
  run.status = toString(recorded.result.status);
  run.failure = recorded.result.failure;
  run.summaryJson = recorded.summary.dump();
  // The CLI's notes on stderr are Python's warnings; they are in the summary too.
  for (const study::WindowAdjustment& adjustment : loaded.adjustments)
    if (PyErr_WarnEx(PyExc_UserWarning, adjustment.reason.c_str(), 1) != 0) throw py::error_already_set();
  if (run.status == "failed")
    if (PyErr_WarnEx(PyExc_RuntimeWarning, ("the run failed: " + run.failure).c_str(), 1) != 0)
      throw py::error_already_set();
  return run;
}

}  // namespace

void bindRun(py::module_& module) {
  py::class_<PyRun> runClass(module, "Run",
                             "A dynamic run (buoysim.simulate): arrays at every output time, SI units, Z positive down");
  struct Series {
    const char* name;
    std::vector<double> PyRun::*values;
    const char* doc;
  };
  for (const Series& one : {Series{"time", &PyRun::time_s, "(n_times,) s"},
                            Series{"top_tension", &PyRun::topTension_N, "(n_times,) N, the element at the top (buoy or fairlead)"},
                            Series{"anchor_tension", &PyRun::anchorTension_N, "(n_times,) N"},
                            Series{"buoy_draft", &PyRun::buoyDraft_m, "(n_times,) m"},
                            Series{"surface_elevation", &PyRun::surfaceElevation_m,
                                   "(n_times,) m, eta at the buoy, positive up"}})
    runClass.def_property_readonly(
        one.name, [values = one.values](const py::object& self) { return series(self, values); }, one.doc);
  runClass.def_property_readonly("scene", [](const PyRun& run) { return run.scene; }, "the scene as run")
      .def_readonly("status", &PyRun::status, "'completed', 'interrupted' or 'failed'")
      .def_readonly("failure", &PyRun::failure, "why it failed (node or element, time, quantity)")
      .def_property_readonly(
          "nodes",
          [](const py::object& self) {
            const PyRun& run = self.cast<const PyRun&>();
            return sharedArray(run.nodes_m, {timeCount(run), nodeCount(run), 3}, self);
          },
          "(n_times, n_nodes, 3) X, Y, Z down in m; node 0 the buoy's bottom, the last the anchor")
      .def_property_readonly(
          "fairlead_force",
          [](const py::object& self) -> py::object {
            const PyRun& run = self.cast<const PyRun&>();
            if (!prescribedTop(run)) return py::none();
            return sharedArray(run.fairleadForce_N, {timeCount(run), 3}, self);
          },
          "(n_times, 3) N, the line's load on a prescribed top (X, Y, Z down); None for a buoy")
      .def_property_readonly(
          "element_tension",
          [](const py::object& self) -> py::object {
            const PyRun& run = self.cast<const PyRun&>();
            if (!run.scene.scene.simulation.element_tensions) return py::none();
            return sharedArray(run.elementTension_N, {timeCount(run), nodeCount(run) - 1}, self);
          },
          "(n_times, n_elements) N when asked (element_tensions=True or simulation.element_tensions), else None")
      .def_property_readonly("summary", [](const PyRun& run) { return toPython(run.summaryJson); },
                             "summary.json as a dict")
      .def("columns", &timeseriesColumns, "the columns of timeseries.csv as a dict of arrays")
      .def("to_pandas", &toPandas, "timeseries.csv as a pandas DataFrame (needs pandas)")
      .def("__len__", [](const PyRun& run) { return run.frames.size(); })
      .def("__repr__", [](const PyRun& run) {
        return fmt::format("<buoysim.Run '{}': {}, {} samples to t = {} s>", run.scene.scene.name, run.status,
                           run.frames.size(), run.frames.empty() ? 0.0 : run.frames.back().time_s);
      });

  module.def("simulate", &simulateScene, py::arg("scene"), py::kw_only(), py::arg("duration") = 0.0,
             py::arg("element_tensions") = py::none(), py::arg("output_dir") = py::none(), py::arg("force") = false,
             py::arg("progress") = false,
             "Statics, then the dynamics, as `buoysim simulate` (duration= as --duration; output_dir= writes "
             "timeseries.csv, nodes.csv and summary.json there, refusing a folder holding outputs unless "
             "force=True). The GIL is released while it runs; Ctrl-C raises KeyboardInterrupt after the "
             "outputs so far are complete files.");
}

}  // namespace buoysim::python
