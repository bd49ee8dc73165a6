#include "python/py_study.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "analysis/run_analysis.hpp"
#include "console/progress_bar.hpp"
#include "core/model/model.hpp"
#include "python/py_run.hpp"
#include "python/py_scene.hpp"
#include "python/python_interrupt.hpp"
#include "scene/scene_loader.hpp"
#include "study/output_folder.hpp"
#include "study/run_duration.hpp"
#include "study/render_settings_from_scene.hpp"
#include "study/run_figures.hpp"
#include "study/run_start.hpp"
#include "study/sweep_file.hpp"
#include "study/sweep_grid.hpp"
#include "study/sweep_runner.hpp"
#include "study/usage_error.hpp"
#include "study/video_window.hpp"
#include "study/vtk_export.hpp"

namespace py = pybind11;

namespace buoysim::python {

namespace {

// vary={key.path: [values]} as the sweep's axes, in the dict's order (the first varies slowest).
std::vector<study::SweepAxis> axesOf(const py::dict& vary) {
  std::vector<study::SweepAxis> axes;
  for (const auto& [key, values] : vary) {
    study::SweepAxis axis{py::str(key).cast<std::string>(), values.cast<std::vector<double>>()};
    if (axis.values.empty()) throw py::value_error(fmt::format("vary: no values for '{}'", axis.keyPath));
    axes.push_back(std::move(axis));
  }
  if (axes.empty()) throw py::value_error("vary: give at least one key path and its values");
  return axes;
}

// sweep.csv as {column: array}: numbers as float arrays (NaN where a run had no samples),
// run_id and status as lists of str; the lbf columns end in _lbf.
py::dict tableColumns(const CsvTable& table) {
  py::dict columns;
  for (std::size_t c = 0; c < table.columns().size(); ++c) {
    const std::string& name = table.columns()[c].name;
    if (name == "run_id" || name == "status") {
      py::list cells;
      for (std::size_t r = 0; r < table.rowCount(); ++r) cells.append(table.cell(r, c));
      columns[py::str(name)] = cells;
      continue;
    }
    py::array_t<double> values(static_cast<py::ssize_t>(table.rowCount()));
    auto view = values.mutable_unchecked<1>();
    for (std::size_t r = 0; r < table.rowCount(); ++r)
      view(static_cast<py::ssize_t>(r)) = table.cell(r, c).empty() ? std::nan("") : table.number(r, c);
    columns[py::str(name)] = values;
  }
  return columns;
}

py::dict sweep(const py::object& what, const py::object& vary, const py::object& set, unsigned threads,
               const std::optional<std::string>& outputDir, bool force, bool progress) {
  const std::vector<std::string> overrides = overridesFrom(set);
  study::SweepDef definition;
  if (py::isinstance<py::str>(what) || py::isinstance(what, py::module_::import("pathlib").attr("Path"))) {
    if (!vary.is_none()) throw py::type_error("sweep: a sweep file names its own vary:; give vary= with a Scene");
    definition = study::loadSweep(py::str(what).cast<std::string>(), overrides);
  } else {
    if (!py::isinstance<py::dict>(vary)) throw py::type_error("sweep: vary= must be a dict {\"key.path\": [values]}");
    const PyScene& scene = what.cast<const PyScene&>();
    std::vector<std::string> sceneOverrides = scene.overrides;
    sceneOverrides.insert(sceneOverrides.end(), overrides.begin(), overrides.end());
    definition = study::sweepOverScene(scene.path, scene.scene.name, sceneOverrides, axesOf(vary.cast<py::dict>()));
  }
  PythonInterrupt interrupt;
  console::ProgressBar progressBar;
  std::optional<CsvTable> table;
  {
    const py::gil_scoped_release released;
    const std::filesystem::path directory = outputDir ? std::filesystem::path(*outputDir) : std::filesystem::path();
    if (!directory.empty()) study::claimOutputDir(directory, force);
    table = study::runSweep(definition, directory, study::Shard{}, threads,
                            interrupt.runControl(progress ? &progressBar : nullptr))
                .rows;
  }
  interrupt.rethrowIfRaised();
  return tableColumns(*table);
}

py::dict recordingDict(const RecordingSummary& summary, const std::filesystem::path& path) {
  py::dict result;
  result["path"] = path.string();
  result["frames"] = summary.frames;
  result["interrupted"] = summary.interrupted;
  result["frames_per_second"] = summary.framesPerSecond();
  return result;
}

py::dict render(const py::object& what, const std::string& path, const py::object& set, double duration_s,
                const std::optional<std::string>& shaderDir) {
  RendererOptions options;
  if (shaderDir) options.shaderDirectory = *shaderDir;
  // Installed beside the package (cmake --install into sys.prefix); else the renderer's search.
  const std::filesystem::path installed =
      std::filesystem::path(py::str(py::module_::import("sys").attr("prefix")).cast<std::string>()) / "share" /
      "buoysim" / "shaders";
  if (!shaderDir && !std::getenv("BUOYSIM_SHADER_DIR") && std::filesystem::is_directory(installed))
    options.shaderDirectory = installed;
  PythonInterrupt interrupt;
  const study::RunControl control = interrupt.runControl(nullptr);
  std::optional<study::VideoResult> video;
  RecorderOutputs outputs;
  outputs.mp4 = path;
  if (py::isinstance<PyRun>(what)) {
    const PyRun& run = what.cast<const PyRun&>();
    if (duration_s > 0.0) throw py::value_error("render(run): the run's duration is its own; give no duration=");
    std::vector<std::string> overrides = run.scene.overrides;
    const std::vector<std::string> more = overridesFrom(set);
    overrides.insert(overrides.end(), more.begin(), more.end());
    SceneDef scene = loadScene(run.scene.path, overrides);
    scene.simulation = run.scene.scene.simulation;  // as run (its duration)
    const py::gil_scoped_release released;
    const std::vector<double> times_s = study::recordedVideoTimes(scene.video, run.frames);
    outputs.mp4Settings = study::recorderOutputsFor(scene, {}).mp4Settings;
    const Model model(scene.model);
    video.emplace(study::renderRecordedFrames(scene, model, run.frames, times_s, outputs, options, control));
  } else {
    const PyScene& given = what.cast<const PyScene&>();
    std::vector<std::string> overrides = given.overrides;
    const std::vector<std::string> more = overridesFrom(set);
    overrides.insert(overrides.end(), more.begin(), more.end());
    const study::RunScene loaded = study::loadSceneForDuration(given.path, overrides, duration_s, true);
    const SceneDef& scene = loaded.scene;
    const py::gil_scoped_release released;
    const study::RunStart start(scene);
    const std::vector<double> times_s = study::simulatedVideoTimes(scene);
    outputs.mp4Settings = study::recorderOutputsFor(scene, {}).mp4Settings;
    video.emplace(study::renderSimulatedWindow(start, times_s, outputs, options, control));
  }
  interrupt.rethrowIfRaised();
  return recordingDict(video->recording, path);
}

// The run (simulated now for a scene, without files) whose frames a figure or a file needs.
py::object runOf(const py::object& what) {
  if (py::isinstance<PyRun>(what)) return what;
  return py::module_::import("buoysim._buoysim").attr("simulate")(what);
}

std::vector<std::string> figures(const py::object& what, const std::string& directory) {
  const py::object runObject = runOf(what);
  const PyRun& run = runObject.cast<const PyRun&>();
  if (run.status != "completed")
    throw std::runtime_error(fmt::format("figures: the run is {}, not completed: no figures", run.status));
  std::vector<std::string> written;
  {
    const py::gil_scoped_release released;
    const SceneDef& scene = run.scene.scene;
    const Model model(scene.model);
    RunAnalysis analysis = study::runAnalysisFor(scene, model);
    for (const Frame& frame : run.frames) analysis(frame);
    study::requireFigureSamples(scene, analysis);
    for (const std::filesystem::path& file : study::writeRunFigures(scene, model, analysis, directory))
      written.push_back(file.string());
  }
  return written;
}

std::string exportVtk(const PyRun& run, const std::string& directory, int every, bool force) {
  if (every < 1) throw py::value_error("export_vtk: every= must be a whole number >= 1");
  if (run.frames.empty()) throw py::value_error("export_vtk: the run holds no frame");
  const SceneDef& scene = run.scene.scene;
  const std::filesystem::path pvd = std::filesystem::path(directory) / (scene.name + ".pvd");
  if (!force && std::filesystem::exists(pvd))
    throw study::UsageError(fmt::format("{} exists: give force=True to replace it", pvd.string()));
  const py::gil_scoped_release released;
  const Model model(scene.model);
  study::VtkExportSettings settings;
  settings.every = every;
  study::VtkExport vtk(model, scene.name, run.frames.front(), directory, settings);
  for (const Frame& frame : run.frames) vtk.add(frame);
  return vtk.finish().string();
}

}  // namespace

void bindStudy(py::module_& module) {
  module.def("sweep", &sweep, py::arg("sweep"), py::kw_only(), py::arg("vary") = py::none(),
             py::arg("set") = py::none(), py::arg("threads") = 0u, py::arg("output_dir") = py::none(),
             py::arg("force") = false, py::arg("progress") = false,
             "Runs a sweep file (a path) or a grid over key paths of a Scene (vary={key.path: [values]}), one run "
             "per thread on all cores (threads=0) as `buoysim sweep`; returns sweep.csv's columns as a dict. "
             "output_dir= writes sweep.csv and each run's files there.");
  module.def("render", &render, py::arg("scene_or_run"), py::arg("path"), py::kw_only(), py::arg("set") = py::none(),
             py::arg("duration") = 0.0, py::arg("shader_dir") = py::none(),
             "Renders the scene's video window (simulated in memory, as `buoysim render`) or a Run's frames (as "
             "`buoysim render --nodes`) into the MP4 at path; set= takes video.* and camera.* keys. Returns "
             "{path, frames, interrupted, frames_per_second}.");
  module.def("figures", &figures, py::arg("scene_or_run"), py::arg("directory"),
             "Writes a run's figures (PNG, SVG, CSV) into directory, as `buoysim figures` writes into figures/; "
             "a Scene is simulated first. Returns the images' paths.");
  module.def("export_vtk", &exportVtk, py::arg("run"), py::arg("directory"), py::kw_only(), py::arg("every") = 1,
             py::arg("force") = false,
             "Writes the run as ParaView files into directory (line .vtp, buoy .vtp, surface .vts per output time, "
             "every n-th; <scene>.pvd), as `buoysim simulate --vtk`. Returns the .pvd's path.");
}

}  // namespace buoysim::python
