// buoysim: simulate a moored navigation buoy and render it headlessly.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <exception>

#include "app/commands.hpp"
#include "scene/scene_loader.hpp"

int main(int argc, char** argv) {
  using namespace buoysim::app;
  CLI::App app{"buoysim: a moored buoy (Driscoll & Nahon 1996), simulated and rendered headlessly"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "buoysim 0.1.0");
  int exitCode = kExitOk;
  addStaticsCommand(app, exitCode);
  addSimulateCommand(app, exitCode);
  addRenderCommands(app, exitCode);
  addFiguresCommand(app, exitCode);
  addSweepCommand(app, exitCode);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  } catch (const buoysim::SceneError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "buoysim: error: {}\n", e.what());
    return kExitRuntimeFailure;
  }
  return exitCode;
}
