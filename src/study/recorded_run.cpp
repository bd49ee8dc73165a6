// The dynamic run every front end records: statics given, the integration with each output
// frame recorded, extra frames for a consumer, stopping on an interrupt or the consumer's word.
#include "study/recorded_run.hpp"

#include <exception>
#include <stdexcept>

#include "analysis/time_cursor.hpp"
#include "study/interrupt.hpp"
#include "study/progress_bar.hpp"
#include "study/run_recorder.hpp"

namespace buoysim::app {

RecordedRun simulateAndRecord(const SceneDef& scene, const std::string& scenePath, const Model& model,
                              const StaticsResult& statics, const std::filesystem::path& outputDir,
                              std::span<const double> extraTimes_s, const FrameSink& extraSink,
                              std::span<const WindowAdjustment> adjustments, bool showProgress) {
  RunRecorder recorder(scene, scenePath, model, outputDir);
  const std::vector<double> grid_s = outputGrid(scene.simulation);
  const std::vector<double> times_s = mergedFrameTimes(grid_s, extraTimes_s);

  ProgressBar progress(showProgress ? "simulate" : "", scene.simulation.duration_s, "x real time");
  const FrameSink extra =
      extraSink ? atTimes(std::vector<double>(extraTimes_s.begin(), extraTimes_s.end()), extraSink) : FrameSink{};
  double lastFrame_s = 0.0;
  // An error of the sink (a file that cannot be written, an encoder) stops the run and is
  // rethrown below; anything else thrown from inside simulate() is the numerics failing.
  std::exception_ptr sinkError;
  const FrameSink sink = [&](const Frame& frame) {
    try {
      recorder.record(frame);
      lastFrame_s = frame.time_s;
      const bool keepGoing = !extra || extra(frame);
      progress.update(frame.time_s);
      return !pollInterrupt() && keepGoing;
    } catch (...) {
      sinkError = std::current_exception();
      return false;
    }
  };
  RecordedRun run;
  try {
    run.result = simulate(model, scene.simulation, statics.state, times_s, sink);
  } catch (const std::exception& error) {
    if (sinkError) std::rethrow_exception(sinkError);
    // The frames so far are valid; the run is reported failed, as a divergence is.
    run.result.status = RunStatus::Failed;
    run.result.failure = error.what();
    run.result.endTime_s = lastFrame_s;
  }
  if (sinkError) std::rethrow_exception(sinkError);
  progress.finish();
  run.summary = recorder.finish(statics, run.result, adjustments);
  return run;
}

}  // namespace buoysim::app
