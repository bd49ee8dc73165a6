#include "study/run_driver.hpp"

#include <exception>

namespace buoysim::study {

SimulationResult driveRun(const RunStart& start, std::span<const double> times_s, const FrameSink& sink,
                          RunLength length) {
  double lastFrame_s = 0.0;
  std::exception_ptr sinkError;
  const FrameSink guarded = [&](const Frame& frame) {
    try {
      const bool keepGoing = sink(frame);
      lastFrame_s = frame.time_s;
      return keepGoing;
    } catch (...) {
      sinkError = std::current_exception();
      return false;
    }
  };
  SimulationResult result;
  try {
    result = length == RunLength::Duration
                 ? simulate(start.model, start.scene.simulation, start.statics.state, times_s, guarded)
                 : simulateThroughLastOutput(start.model, start.scene.simulation, start.statics.state, times_s,
                                             guarded);
  } catch (const std::exception& error) {
    if (sinkError) std::rethrow_exception(sinkError);
    result.status = RunStatus::Failed;
    result.failure = error.what();
    result.endTime_s = lastFrame_s;
  }
  if (sinkError) std::rethrow_exception(sinkError);
  return result;
}

}  // namespace buoysim::study
