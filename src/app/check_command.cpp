// `buoysim check SCENE [--set ...]`: loads and validates the scene exactly as a run would,
// runs nothing, writes nothing, and prints every resolved parameter with its unit and
// where it came from (a file position, a --set, or the default). Exit 0, or 2 with the
// scene's errors on stderr. An assessment file (FILE.assess.yaml) is checked as `assess`
// reads it, and its own parameters printed likewise.
#include <fmt/core.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "study/assessment/assessment_file.hpp"
#include "study/scene_parameters.hpp"
#include "scene/scene_loader.hpp"

namespace buoysim::app {

using study::ParameterRow;
using study::parameterTable;
using study::sceneParameters;

namespace {

struct CheckOptions {
  std::string scenePath;
  std::vector<std::string> overrides;
};

// An assessment file (*.assess.yaml): every run's scene checked as `assess` would, its own
// parameters listed; the scene's are `check SCENE`'s.
void checkAssessment(const CheckOptions& options) {
  const study::Assessment assessment = study::loadAssessment(options.scenePath, options.overrides);
  const std::vector<ParameterRow> rows =
      study::recordParameters(assessment.def, assessment.origins, study::assessmentUnitOf);
  const auto defaults = std::count_if(rows.begin(), rows.end(), [](const ParameterRow& row) { return row.isDefault; });
  fmt::print("{}: valid assessment '{}' of scene '{}' ({}): {} cases, {} runs; {} parameters, {} of them defaults\n",
             options.scenePath, assessment.name, assessment.scene.scene.name, assessment.scenePath,
             assessment.cases.size(), assessment.runs.size(), rows.size(), defaults);
  fmt::print("{}", parameterTable(rows));
}

void checkScene(const CheckOptions& options) {
  if (options.scenePath.ends_with(".assess.yaml")) return checkAssessment(options);
  const LoadedScene loaded = loadSceneDetailed(options.scenePath, options.overrides);
  const std::vector<ParameterRow> rows = sceneParameters(loaded);
  const auto defaults = std::count_if(rows.begin(), rows.end(), [](const ParameterRow& row) { return row.isDefault; });
  fmt::print("{}: valid scene '{}': {} parameters, {} of them defaults\n", options.scenePath, loaded.scene.name,
             rows.size(), defaults);
  fmt::print("{}", parameterTable(rows));
}

}  // namespace

void addCheckCommand(CLI::App& app, int& exitCode) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* command = app.add_subcommand("check", "Validate a scene without running it and print every parameter "
                                                  "with its unit and where it came from (file, --set or default)");
  command->add_option("scene", options->scenePath,
                      "Scene file (YAML), e.g. scenes/paper.yaml, or an assessment file (*.assess.yaml)")
      ->required();
  command->add_option("--set", options->overrides,
                      "Override a scene parameter by its key path, e.g. --set waves.height_m=2 (repeatable)");
  command->callback([options, &exitCode] {
    checkScene(*options);
    exitCode = kExitOk;
  });
}

}  // namespace buoysim::app
