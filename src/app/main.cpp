// buoysim: simulate a moored navigation buoy and render it headlessly.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>

#include "app/commands.hpp"
#include "study/usage_error.hpp"
#include "runs/run_file_error.hpp"
#include "scene/scene_loader.hpp"

namespace {

// A report piped into a full disk (or /dev/full) must not end in exit code 0.
int checkedStdout(int exitCode) {
  if (std::fflush(stdout) == 0 && std::ferror(stdout) == 0) return exitCode;
  const int error = errno;
  fmt::print(stderr, "buoysim: error: cannot write to the standard output: {}\n", std::strerror(error));
  return exitCode == buoysim::app::kExitOk ? buoysim::app::kExitRuntimeFailure : exitCode;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace buoysim::app;
  CLI::App app{"buoysim: a moored buoy (Driscoll & Nahon 1996), simulated and rendered headlessly"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "buoysim 0.1.0");
  int exitCode = kExitOk;
  addCheckCommand(app, exitCode);
  addStaticsCommand(app, exitCode);
  addSimulateCommand(app, exitCode);
  addRenderCommands(app, exitCode);
  addFiguresCommand(app, exitCode);
  addSweepCommand(app, exitCode);
  addFitCommand(app, exitCode);
  addAssessCommand(app, exitCode);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return checkedStdout(code == 0 ? kExitOk : kExitBadInput);
  } catch (const buoysim::SceneError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return checkedStdout(kExitBadInput);
  } catch (const buoysim::RunFileError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return checkedStdout(kExitBadInput);
  } catch (const buoysim::study::UsageError& e) {
    fmt::print(stderr, "buoysim: error: {}\n", e.what());
    return checkedStdout(kExitBadInput);
  } catch (const std::exception& e) {
    fmt::print(stderr, "buoysim: error: {}\n", e.what());
    return checkedStdout(kExitRuntimeFailure);
  } catch (...) {
    fmt::print(stderr, "buoysim: error: an unknown exception ended the run\n");
    return checkedStdout(kExitRuntimeFailure);
  }
  return checkedStdout(exitCode);
}
