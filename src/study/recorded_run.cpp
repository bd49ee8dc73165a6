#include "study/recorded_run.hpp"

#include <algorithm>

#include "analysis/time_cursor.hpp"
#include "study/consumer_clock.hpp"
#include "study/run_driver.hpp"

namespace buoysim::study {

FrameConsumer onOutputGrid(const SceneDef& scene, FrameSink sink) {
  return {outputGrid(scene.simulation), std::move(sink)};
}

RecordedRun recordRun(const RunStart& start, const std::string& scenePath, const std::filesystem::path& outputDir,
                      std::span<const FrameConsumer> consumers, const RunControl& control,
                      std::span<const WindowAdjustment> adjustments) {
  const SceneDef& scene = start.scene;
  RunRecorder recorder(scene, scenePath, start.model, outputDir);
  std::vector<double> times_s = outputGrid(scene.simulation);
  std::vector<FrameSink> sinks;
  for (const FrameConsumer& consumer : consumers) {
    // A consumer's time within the tolerance of one already asked for takes that frame.
    times_s = mergedFrameTimes(times_s, consumer.times_s);
    sinks.push_back(atTimes(consumer.times_s, consumer.sink));
  }

  ProgressReport progress(control.progress, "simulate", scene.simulation.duration_s, "x real time");
  ConsumerClock consumersClock;
  const FrameSink sink = [&](const Frame& frame) {
    recorder.record(frame);
    const bool keepGoing = consumersClock.timed([&] {
      return std::all_of(sinks.begin(), sinks.end(), [&frame](const FrameSink& consumer) { return consumer(frame); });
    });
    progress.update(frame.time_s);
    return !control.stepStops() && keepGoing;
  };
  RecordedRun run;
  run.result = driveRun(start, times_s, sink);
  consumersClock.takeOffFrom(run.result);
  progress.finish();
  nlohmann::json entries = nlohmann::json::object();
  for (const FrameConsumer& consumer : consumers) entries.update(consumer.summaryEntries);
  run.summary = recorder.finish(start.statics, run.result, adjustments, entries);
  const TensionWindowStatistics& window = recorder.statistics();
  run.top_N = window.top_N;
  run.anchor_N = window.anchor_N;
  run.buoyDraft_m = window.buoyDraft_m;
  run.extremes = recorder.extremes();
  run.maxUtilisation = recorder.maxUtilisation();
  return run;
}

}  // namespace buoysim::study
