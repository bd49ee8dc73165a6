// The command line's SIGINT / SIGTERM become a flag that its commands hand to study's long
// loops as their stop callback (study/run_control.hpp), so that a run stops after the current
// sample or frame and still closes its files properly. A second signal is not caught: it
// ends the process at once (a user pressing Ctrl-C twice means it), which still leaves no
// partial file under a final name (io/atomic_file.hpp).
//
// Test hook: with BUOYSIM_TEST_RAISE_SIGNAL_AFTER_FRAMES=N in the environment the process
// raises the signal itself at the N-th pollInterrupt() (SIGINT, or the one named by
// BUOYSIM_TEST_RAISE_SIGNAL=INT|TERM), so that a test interrupts a run at an exact frame
// without sleeping or racing it. Read by installInterruptHandlers(); never set it otherwise.
#pragma once

#include "study/run_control.hpp"

namespace buoysim::app {

// Installs the handlers and reads the test hook; call once, just before the loop.
void installInterruptHandlers();

// Whether a signal arrived; a pure query (exit codes, summaries).
bool interruptRequested();

// The call for loops that can stop: once per finished sample or frame, then stop if it
// returns true. Counts frames for the test hook.
bool pollInterrupt();

// 130 after SIGINT, 143 after SIGTERM, 0 when no signal arrived.
int interruptExitCode();

// What a command gives study's runs: pollInterrupt after each sample or frame,
// interruptRequested for a look that counts none, and its progress sink.
study::RunControl signalRunControl(study::ProgressSink* progress);

}  // namespace buoysim::app
