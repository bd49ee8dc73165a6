// The subcommands of the buoysim command line, one file each. Each add* function
// registers its subcommand with CLI11 and stores the exit code of its run in exitCode.
#pragma once

#include <CLI/CLI.hpp>

namespace buoysim::app {

// Exit codes, documented in the README.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntimeFailure = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInterrupted = 130;  // 128 + SIGINT; 143 = 128 + SIGTERM

void addCheckCommand(CLI::App& app, int& exitCode);
void addStaticsCommand(CLI::App& app, int& exitCode);
void addSimulateCommand(CLI::App& app, int& exitCode);
void addRenderCommands(CLI::App& app, int& exitCode);  // render and run
void addFiguresCommand(CLI::App& app, int& exitCode);
void addSweepCommand(CLI::App& app, int& exitCode);
void addFitCommand(CLI::App& app, int& exitCode);
void addAssessCommand(CLI::App& app, int& exitCode);

}  // namespace buoysim::app
