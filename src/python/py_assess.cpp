#include "python/py_assess.hpp"

#include <pybind11/stl.h>

#include <fmt/format.h>

#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "console/progress_bar.hpp"
#include "report/content_digest.hpp"
#include "python/py_scene.hpp"
#include "python/python_interrupt.hpp"
#include "study/assessment/assessment_file.hpp"
#include "study/assessment/assessment_outputs.hpp"
#include "study/assessment/assessment_runs.hpp"
#include "study/output_folder.hpp"
#include "study/parallel_runs.hpp"
#include "study/sweep_runner.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace buoysim::python {

namespace {

struct PyAssessment {
  study::Assessment assessment;
};

fs::path outputDirOf(const study::Assessment& assessment, const std::optional<std::string>& outputDir) {
  return outputDir ? fs::path(*outputDir) : study::defaultAssessmentOutputDir(assessment);
}

// A stop that left runs unfinished, or failed runs: what the CLI reports as an error (exit 1).
void requireCompleted(const study::Assessment& assessment, const study::AssessmentRuns& runs, const fs::path& outputDir) {
  const study::UnfinishedRuns tally = study::unfinishedRuns(assessment, runs);
  if (runs.interrupted)
    throw std::runtime_error(fmt::format("assessment '{}' stopped with {} of {} runs finished; {} keeps them: the same "
                                         "call resumes",
                                         assessment.name, tally.shardRuns - tally.unfinished, tally.shardRuns,
                                         (outputDir / study::kAssessmentCacheFolder).string()));
  if (tally.unfinished > 0)
    throw std::runtime_error(fmt::format("{} of {} runs failed: no verdicts without them\n{}", tally.unfinished,
                                         tally.shardRuns, fmt::join(tally.failures, "\n")));
}

// RuntimeError unless every run is in directory's cache: "N of M runs are <where> (the first: id); <then>".
void requireCached(const study::Assessment& assessment, const fs::path& directory, const std::string& where,
                   const std::string& then) {
  const std::vector<std::string> missing = study::uncachedRuns(assessment, directory);
  if (!missing.empty())
    throw std::runtime_error(fmt::format("{} of {} runs are {} (the first: {}); {}", missing.size(),
                                         assessment.runs.size(), where, missing.front(), then));
}

py::dict resultDict(const study::Assessment& assessment, const study::AssessmentRuns& runs, const fs::path& outputDir,
                    const std::optional<study::AssessmentOutputs>& outputs) {
  py::dict result;
  result["output_dir"] = outputDir.string();
  result["cache"] = (outputDir / study::kAssessmentCacheFolder).string();
  result["runs"] = assessment.runs.size();
  result["from_cache"] = runs.fromCache;
  result["ran"] = runs.ran;
  result["report"] = outputs ? py::object(py::str(outputs->report.string())) : py::object(py::none());
  result["verdicts"] = outputs ? toPython(readFileBytes(outputs->verdicts)) : py::object(py::none());
  result["pdf"] = outputs && outputs->pdf ? py::object(py::str(outputs->pdf->string())) : py::object(py::none());
  return result;
}

struct AssessCall {
  unsigned threads = 0;
  study::Shard shard;
  study::AssessmentOutputOptions outputs;
  bool progress = false;
};

// `buoysim assess`'s work with the GIL released: prepare (the folder claimed, shards merged),
// the runs made or read back into directory and, unsharded and all completed, the outputs.
py::dict assessInto(const study::Assessment& assessment, const fs::path& directory, const AssessCall& call,
                    const std::function<void()>& prepare) {
  PythonInterrupt interrupt;
  console::ProgressBar progressBar;
  std::optional<study::AssessmentRuns> runs;
  std::optional<study::AssessmentOutputs> outputs;
  {
    const py::gil_scoped_release released;
    prepare();
    const study::RunControl control = interrupt.runControl(call.progress ? &progressBar : nullptr);
    runs = study::runAssessment(assessment, directory, call.threads, control, call.shard);
    if (!interrupt.stopRequested()) {
      requireCompleted(assessment, *runs, directory);
      if (call.shard.count == 1) outputs = study::writeAssessmentOutputs(assessment, *runs, directory, call.outputs, control);
    }
  }
  interrupt.rethrowIfRaised();
  return resultDict(assessment, *runs, directory, outputs);
}

// Every run read back from outputDir's cache (RuntimeError naming the first missing) and the
// outputs written from them: `buoysim assess --merge`'s second half.
py::dict writeOutputsFromCache(const PyAssessment& self, const std::optional<std::string>& outputDir, bool noVideo,
                               bool pdf, bool progress) {
  const study::Assessment& assessment = self.assessment;
  const fs::path directory = outputDirOf(assessment, outputDir);
  const AssessCall call{1, {}, {.video = !noVideo, .pdf = pdf}, progress};
  return assessInto(assessment, directory, call, [&] {
    requireCached(assessment, directory, "not in " + (directory / study::kAssessmentCacheFolder).string(),
                  "no report without them");
  });
}

py::dict assessLocal(const std::string& path, const std::optional<std::string>& outputDir, const py::object& set,
                     unsigned threads, const std::optional<std::string>& shardText,
                     const std::optional<std::vector<std::string>>& mergeDirs, bool noVideo, bool pdf, bool force,
                     bool progress) {
  AssessCall call{threads, {}, {.video = !noVideo, .pdf = pdf}, progress};
  try {
    call.shard = study::parseShard(shardText.value_or("1/1"));
  } catch (const std::invalid_argument& error) {
    throw py::value_error(fmt::format("assess: shard=: {}", error.what()));
  }
  if (mergeDirs && shardText) throw py::value_error("assess: give either shard= or merge=, not both");
  if (mergeDirs && mergeDirs->empty()) throw py::value_error("assess: merge= names no folder");
  const study::Assessment assessment = study::loadAssessment(path, overridesFrom(set));
  const fs::path directory = outputDirOf(assessment, outputDir);
  return assessInto(assessment, directory, call, [&] {
    study::claimOutputDir(directory, force, study::kAssessmentOutputNames);
    if (!mergeDirs) return;
    study::mergeAssessmentShards({mergeDirs->begin(), mergeDirs->end()}, directory);
    requireCached(assessment, directory, "in none of the merged folders", "run their shards first");
  });
}

py::list runList(const PyAssessment& self) {
  const study::Assessment& assessment = self.assessment;
  py::list runs;
  for (const study::AssessmentRun& run : assessment.runs) {
    const study::AssessmentCase& entry = assessment.cases[run.caseIndex];
    py::dict item;
    item["index"] = run.index;
    item["id"] = run.id;
    item["case"] = entry.name;
    item["design_storm"] = entry.designStorm;
    item["seed"] = run.seedNumber;
    item["key"] = study::assessedRunKey(assessment, run);
    item["cost"] = study::estimatedRunCost(run.scene);
    runs.append(item);
  }
  return runs;
}

py::dict runOne(const PyAssessment& self, std::size_t index) {
  PythonInterrupt interrupt;
  study::AssessedRunRecord made;
  {
    const py::gil_scoped_release released;
    made = study::runAssessedRun(self.assessment, index, interrupt.runControl(nullptr));
  }
  interrupt.rethrowIfRaised();
  py::dict result;
  result["status"] = std::string(toString(made.status));
  result["failure"] = made.failure;
  result["key"] = made.key;
  result["record"] = made.record.empty() ? py::object(py::none()) : py::object(py::str(made.record));
  return result;
}

}  // namespace

void bindAssess(py::module_& module) {
  module.def("_assess_local", &assessLocal, py::arg("assessment"), py::kw_only(), py::arg("output_dir") = py::none(),
             py::arg("set") = py::none(), py::arg("threads") = 0u, py::arg("shard") = py::none(),
             py::arg("merge") = py::none(), py::arg("no_video") = false, py::arg("pdf") = false,
             py::arg("force") = false, py::arg("progress") = false,
             "`buoysim assess` in this process (buoysim.assess without a client).");

  py::class_<PyAssessment>(module, "_Assessment",
                           "An assessment file loaded as `buoysim assess` loads it, for buoysim.assess on a Dask cluster")
      .def(py::init([](const std::string& path, const py::object& set) {
             return PyAssessment{study::loadAssessment(path, overridesFrom(set))};
           }),
           py::arg("path"), py::kw_only(), py::arg("set") = py::none())
      .def_property_readonly("name", [](const PyAssessment& self) { return self.assessment.name; })
      .def_property_readonly("runs", &runList,
                             "[{index, id, case, design_storm, seed, key, cost}]: key is the run's cache key (its "
                             "scene, checks and the software's version), cost the pool's estimate of its wall time "
                             "(relative)")
      .def("input_files",
           [](const PyAssessment& self) {
             std::vector<std::string> files;
             for (const fs::path& file : study::assessmentInputFiles(self.assessment)) files.push_back(file.string());
             return files;
           },
           "The files it reads: the assessment file, the scene file, the data tables")
      .def("default_output_dir",
           [](const PyAssessment& self) { return study::defaultAssessmentOutputDir(self.assessment).string(); })
      .def("claim_output_dir",
           [](const PyAssessment&, const std::string& outputDir, bool force) {
             study::claimOutputDir(outputDir, force, study::kAssessmentOutputNames);
           },
           py::arg("output_dir"), py::arg("force"))
      .def("uncached",
           [](const PyAssessment& self, const std::string& outputDir) {
             return study::uncachedRuns(self.assessment, outputDir);
           },
           py::arg("output_dir"), "The ids of the runs whose record output_dir's cache lacks (or holds another key of)")
      .def("run", &runOne, py::arg("index"),
           "Makes run `index` alone on this thread as `buoysim assess` makes it (the GIL released); writes no file. "
           "Returns {status, failure, key, record}: record the cache file's text when it completed, else None")
      .def("store",
           [](const PyAssessment& self, const std::string& outputDir, std::size_t index, const std::string& record) {
             study::storeAssessedRunRecord(self.assessment, outputDir, index, record);
           },
           py::arg("output_dir"), py::arg("index"), py::arg("record"),
           "Keeps a run's record (run()'s) in output_dir's cache; RuntimeError when it holds another key")
      .def("write_outputs", &writeOutputsFromCache, py::kw_only(), py::arg("output_dir") = py::none(),
           py::arg("no_video") = false, py::arg("pdf") = false, py::arg("progress") = false,
           "Reads every run back from output_dir's cache and writes the report as `buoysim assess --merge` does");
}

}  // namespace buoysim::python
