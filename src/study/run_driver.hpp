// The one loop every dynamic run goes through (recorded runs alone or on a pool, a video
// simulated in memory), and how it ends:
// - the sink returns false (a consumer or the stop callback said so): Interrupted, the
//   frames so far delivered;
// - the sink throws (a file that cannot be written, an encoder): the run stops and the
//   exception is rethrown to the caller, whose outputs are not whole;
// - the numerics throw (anything else thrown from inside the integration): the run ends
//   Failed at the last frame delivered, whose outputs stay valid, as a divergence does.
#pragma once

#include <span>

#include "core/frame.hpp"
#include "core/simulation.hpp"
#include "study/run_start.hpp"

namespace buoysim::study {

enum class RunLength {
  Duration,         // to simulation.duration_s (a recorded run)
  ThroughLastTime,  // to the last of the times (a video's frames; nothing after is integrated)
};

SimulationResult driveRun(const RunStart& start, std::span<const double> times_s, const FrameSink& sink,
                          RunLength length = RunLength::Duration);

}  // namespace buoysim::study
