// How busy the machine is while a benchmark runs: every number the benches print is a number
// on a machine of this load (issue 22), since other work on a shared machine slows a run.
#pragma once

#include <string>

namespace buoysim::bench {

// "2.40 2.16 1.69 (1, 5, 15 min) on 2 cores" from /proc/loadavg; "unknown" where it is
// unreadable.
std::string loadAverageText();
// The 1-minute load average; NaN where /proc/loadavg is unreadable.
double oneMinuteLoad();

}  // namespace buoysim::bench
