// SIGINT / SIGTERM become a flag that long loops poll, so that a run stops after the current
// sample or frame and still closes its files properly.
#pragma once

namespace buoysim::app {

void installInterruptHandlers();
bool interruptRequested();
// 130 after SIGINT, 143 after SIGTERM, 0 when no signal arrived.
int interruptExitCode();

}  // namespace buoysim::app
