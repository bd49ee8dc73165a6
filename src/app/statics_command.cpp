// `buoysim statics SCENE`: the static equilibrium in the mean current, waves off.
#include <fmt/core.h>

#include <stdexcept>

#include "app/commands.hpp"
#include "app/run_printout.hpp"
#include "app/scene_options.hpp"
#include "study/output_folder.hpp"
#include "study/statics_gate.hpp"
#include "study/statics_report.hpp"
#include "core/model/model.hpp"
#include "core/statics/statics.hpp"

namespace buoysim::app {

using study::claimOutputDir;
using study::staticsProblem;

void addStaticsCommand(CLI::App& app, int& exitCode) {
  auto options = std::make_shared<SceneOptions>();
  CLI::App* command = app.add_subcommand("statics", "Solve the static equilibrium (mean current, no waves) and "
                                                    "write its profile (CSV) and tensions (JSON)");
  addSceneOptions(*command, *options);
  command->callback([options, &exitCode] {
    const SceneDef scene = loadSceneWith(*options);
    const std::filesystem::path outputDir = outputDirFor(*options, scene);
    claimOutputDir(outputDir, options->force);
    const Model model(scene.model);
    const StaticsResult statics = solveStatics(model);
    study::writeStaticsOutputs(scene, options->scenePath, model, statics, outputDir);
    printStatics(scene, model, statics);
    fmt::print("wrote {}/statics_profile.csv, statics.json\n", outputDir.string());
    // The files say what the solver found; an equilibrium the line cannot carry is still a failure.
    if (const auto problem = staticsProblem(model, statics)) throw std::runtime_error(problem->message);
    exitCode = statics.converged ? kExitOk : kExitRuntimeFailure;
  });
}

}  // namespace buoysim::app
