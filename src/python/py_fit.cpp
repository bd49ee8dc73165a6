#include "python/py_fit.hpp"

#include <pybind11/stl.h>

#include <fmt/format.h>

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <unistd.h>

#include "io/atomic_file.hpp"
#include "python/py_scene.hpp"
#include "python/python_interrupt.hpp"
#include "scene/scene_error.hpp"
#include "study/fit/fit_file.hpp"
#include "study/fit/fit_run.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace buoysim::python {

namespace {

// Where a dict's problems are said to be: it has no file, so no line or column.
constexpr const char* kDictSource = "fit dict";

bool isPath(const py::object& value) {
  return py::isinstance<py::str>(value) || py::isinstance(value, py::module_::import("os").attr("PathLike"));
}

std::string pathText(const py::object& value) {
  return py::str(py::module_::import("os").attr("fspath")(value)).cast<std::string>();
}

// The dict as the text of a fit file: JSON (which YAML reads), its `scene` made absolute
// against the working directory, as a dict has no folder of its own. numpy scalars are
// written as the numbers they hold, paths as their text.
std::string fitFileText(const py::dict& given) {
  py::dict fit;
  for (const auto& [key, value] : given) fit[key] = value;  // the caller's dict stays as it was
  if (fit.contains("scene") && isPath(fit["scene"])) fit["scene"] = fs::absolute(pathText(fit["scene"])).string();
  const py::cpp_function plain([](const py::object& value) -> py::object {
    if (py::hasattr(value, "item")) return value.attr("item")();
    return py::str(pathText(value));
  });
  const py::object text =
      py::module_::import("json").attr("dumps")(fit, py::arg("indent") = 2, py::arg("default") = plain);
  return "# The dict given to buoysim.fit, as a fit file (JSON is YAML): buoysim fit <this file> runs it again.\n" +
         text.cast<std::string>() + "\n";
}

// The fit file's text in a file of its own while it loads.
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::string& text) {
    std::string name = (fs::temp_directory_path() / "buoysim-fit-XXXXXX.yaml").string();
    const int descriptor = ::mkstemps(name.data(), 5);
    if (descriptor < 0) throw std::runtime_error(fmt::format("cannot create a temporary file like {}", name));
    ::close(descriptor);
    path_ = name;
    std::ofstream(path_, std::ios::binary) << text;
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    std::error_code ignored;
    fs::remove(path_, ignored);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// loadFit on the dict's text; its problems are the CLI's, said of the dict.
study::FitDef loadFitDict(const std::string& text, const std::vector<std::string>& overrides) {
  const TemporaryFile file(text);
  try {
    return study::loadFit(file.path(), overrides);
  } catch (const SceneError& error) {
    std::vector<Diagnostic> diagnostics = error.diagnostics();
    for (Diagnostic& diagnostic : diagnostics)
      if (diagnostic.where.source == file.path()) diagnostic.where = SourceLocation{kDictSource};
    throw SceneError(std::move(diagnostics));
  }
}

py::object optionalNumber(const std::optional<double>& value) {
  return value ? py::object(py::float_(*value)) : py::object(py::none());
}

py::dict progressDict(const study::FitDef& fit, const study::FitProgress& progress) {
  const study::FitEvaluation& evaluation = *progress.evaluation;
  py::dict values;
  for (std::size_t p = 0; p < fit.parameters.size(); ++p) values[py::str(fit.parameters[p].keyPath)] = evaluation.values[p];
  py::dict entry;
  entry["number"] = evaluation.number;
  entry["stage"] = evaluation.stage;
  entry["fidelity"] = evaluation.fidelity == study::FitFidelity::Global ? "global" : "full";
  entry["values"] = values;
  entry["objective"] = evaluation.score.objective;
  entry["constraints_met"] = study::meetsConstraints(fit, evaluation.score);
  entry["from_cache"] = evaluation.fromCache;
  entry["new"] = progress.newEvaluations;
  entry["cached"] = progress.cachedEvaluations;
  entry["best"] = optionalNumber(progress.bestFeasibleObjective);
  entry["elapsed_s"] = progress.elapsed_s;
  entry["eta_s"] = optionalNumber(progress.eta_s);
  entry["line"] = study::fitProgressLine(fit, progress);
  return entry;
}

// progress=True: the CLI's progress line on sys.stderr, one per evaluation; a callable: called
// with a dict per evaluation. What the callable raises stops the fit (the cache keeps what
// was done) and is raised again by fit().
study::FitProgressSink progressSink(const py::object& progress, const study::FitDef& fit, std::exception_ptr& raised) {
  if (progress.is_none() || (py::isinstance<py::bool_>(progress) && !progress.cast<bool>())) return {};
  const bool callable = PyCallable_Check(progress.ptr()) != 0;
  if (!callable && !py::isinstance<py::bool_>(progress))
    throw py::type_error("fit: progress= must be True, False or a callable taking a dict");
  return [progress, callable, &fit, &raised](const study::FitProgress& state) {
    const py::gil_scoped_acquire gil;
    try {
      if (callable) {
        progress(progressDict(fit, state));
      } else {
        const py::object errors = py::module_::import("sys").attr("stderr");
        errors.attr("write")(study::fitProgressLine(fit, state) + "\n");
        errors.attr("flush")();
      }
    } catch (py::error_already_set&) {
      raised = std::current_exception();
      throw study::FitStopped("stopped by the progress callback");
    }
  };
}

py::list pathList(const study::FitFiles& files) {
  py::list paths;
  for (const fs::path& path : {files.fittedScene, files.reportMarkdown, files.reportJson}) paths.append(path.string());
  for (const fs::path& path : files.figures) paths.append(path.string());
  return paths;
}

py::dict fit(const py::object& what, const py::object& outputDir, unsigned threads, const py::object& progress,
             const py::object& set, bool fresh, bool force, const std::optional<std::size_t>& stopAfter) {
  const std::vector<std::string> overrides = overridesFrom(set);
  std::optional<std::string> dictText;
  study::FitDef definition;
  if (py::isinstance<py::dict>(what)) {
    dictText = fitFileText(what.cast<py::dict>());
    definition = loadFitDict(*dictText, overrides);
  } else if (isPath(what)) {
    definition = study::loadFit(pathText(what), overrides);
  } else {
    throw py::type_error("fit: expected a fit file's path or a dict with a fit file's keys");
  }
  if (stopAfter && *stopAfter == 0) throw py::value_error("fit: stop_after= must be a whole number >= 1");

  study::FitRunOptions options;
  options.outputDir = outputDir.is_none() ? study::defaultFitOutputDir(definition) : fs::path(pathText(outputDir));
  // A dict's fit file is kept beside its outputs, where the report and fitted.yaml name it.
  if (dictText) definition.path = (options.outputDir / (definition.name + ".fit.yaml")).string();
  options.threads = threads;
  options.fresh = fresh;
  options.force = force;
  options.stopAfterNew = stopAfter;
  PythonInterrupt interrupt;
  options.stopRequested = [&interrupt] { return interrupt.stopRequested(); };
  std::exception_ptr raised;
  options.progress = progressSink(progress, definition, raised);

  study::FitRun run(definition, options);
  if (dictText) writeFileAtomically(definition.path, *dictText);
  if (!run.evaluator().cacheNote().empty())
    if (PyErr_WarnEx(PyExc_UserWarning, run.evaluator().cacheNote().c_str(), 1) != 0) throw py::error_already_set();
  std::optional<study::FitFiles> files;
  std::optional<std::string> stopped;
  {
    const py::gil_scoped_release released;
    try {
      files = run.run();
    } catch (const study::FitStopped& stop) {
      stopped = stop.what();
    }
  }
  if (raised) std::rethrow_exception(raised);
  interrupt.rethrowIfRaised();

  py::dict result;
  result["output_dir"] = options.outputDir.string();
  result["cache"] = run.cachePath().string();
  result["stopped"] = stopped ? py::object(py::str(*stopped + " (stop_after)")) : py::object(py::none());
  result["report"] = files ? toPython(study::fitReportJson(run.outcome()).dump()) : py::object(py::none());
  result["fitted_scene"] = files ? py::object(py::str(files->fittedScene.string())) : py::object(py::none());
  result["files"] = files ? pathList(*files) : py::list();
  if (files && !run.outcome().search.feasible)
    if (PyErr_WarnEx(PyExc_RuntimeWarning,
                     "fit: no evaluated point meets every constraint (the report's is the least violating one)",
                     1) != 0)
      throw py::error_already_set();
  return result;
}

}  // namespace

void bindFit(py::module_& module) {
  module.def("fit", &fit, py::arg("fit"), py::kw_only(), py::arg("output_dir") = py::none(), py::arg("threads") = 0u,
             py::arg("progress") = false, py::arg("set") = py::none(), py::arg("fresh") = false,
             py::arg("force") = false, py::arg("stop_after") = py::none(),
             "Identifies a fit file's parameters (a path, or a dict with a fit file's keys) as `buoysim fit`: the "
             "same search, cache, outputs and numbers. Returns {report: fit_report.json as a dict, fitted_scene: "
             "the path of fitted.yaml, files, output_dir, cache, stopped}. output_dir defaults to output/<name>; "
             "progress=True prints the CLI's progress line, a callable gets a dict per evaluation. The GIL is "
             "released while it runs; Ctrl-C raises KeyboardInterrupt and the cache keeps every evaluation done: "
             "the same call resumes.");
}

}  // namespace buoysim::python
