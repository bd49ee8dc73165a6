#include "study/video_window.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>

#include "analysis/run_analysis.hpp"
#include "analysis/time_window.hpp"
#include "report/report_preview.hpp"
#include "runs/external_run.hpp"
#include "study/consumer_clock.hpp"
#include "study/run_driver.hpp"
#include "study/render_settings_from_scene.hpp"
#include "study/usage_error.hpp"

namespace buoysim::study {

namespace {

// The painter of a simulated window, after its preview pass from the statics.
Painter previewedPainter(const RunStart& start, const std::vector<double>& times_s, const RendererOptions& options,
                         const RunControl& control) {
  return makePainter(start.scene, start.model, start.statics.frame,
                     previewReport(start.model, start.scene.simulation, start.statics.state, times_s,
                                   [&control] { return !control.stopAsked(); }),
                     options);
}

}  // namespace

VideoResult renderSimulatedWindow(const RunStart& start, const std::vector<double>& times_s,
                                  const RecorderOutputs& outputs, const RendererOptions& options,
                                  const RunControl& control) {
  ProgressReport progress(control.progress, "render", static_cast<double>(times_s.size()), "frames/s");
  VideoResult video;
  video.painter = previewedPainter(start, times_s, options, control);
  VideoRecorder recorder(
      *video.painter.painter, outputs, [&control] { return control.stepStops(); },
      [&progress](int written) { progress.update(written); });
  ConsumerClock drawingClock;
  video.run = driveRun(
      start, times_s,
      [&](const Frame& frame) { return drawingClock.timed([&] { return recorder.addFrame(frame); }); },
      RunLength::ThroughLastTime);
  drawingClock.takeOffFrom(video.run);
  video.recording = recorder.finish();
  progress.finish();
  return video;
}

VideoOfRun::VideoOfRun(const RunStart& start, std::vector<double> times_s, const RecorderOutputs& outputs,
                       const RendererOptions& options, const RunControl& control)
    : times_s_(std::move(times_s)),
      painter_(previewedPainter(start, times_s_, options, control)),
      // The run's samples ask the stop that counts; a frame only looks.
      recorder_(*painter_.painter, outputs, [control] { return control.stopAsked(); }) {}

FrameConsumer VideoOfRun::consumer() {
  return {times_s_, [this](const Frame& frame) { return recorder_.addFrame(frame); },
          {{"video_colour_scale", videoColourScaleJson(painter_.colourScale)}}};
}

VideoResult VideoOfRun::finish(const SimulationResult& run) {
  VideoResult video;
  video.recording = recorder_.finish();
  video.run = run;
  video.painter = std::move(painter_);
  return video;
}

std::vector<double> simulatedVideoTimes(const SceneDef& scene) {
  std::vector<double> times_s = study::videoFrameTimes(scene.video, scene.simulation.duration_s);
  if (times_s.empty())
    throw UsageError(fmt::format("the video window (start {} s, duration {} s) holds no frame of the {} s run",
                                 scene.video.start_s, scene.video.duration_s, scene.simulation.duration_s));
  return times_s;
}

std::vector<double> recordedVideoTimes(const VideoDef& video, const std::vector<Frame>& frames) {
  if (frames.empty()) throw UsageError("the run holds no frame to render");
  const double first_s = frames.front().time_s, last_s = frames.back().time_s;
  const std::vector<double> all_s = study::videoFrameTimes(video, last_s);
  std::vector<double> times_s;
  std::copy_if(all_s.begin(), all_s.end(), std::back_inserter(times_s), [&](double t) { return TimeWindow{.start_s = first_s}.contains(t); });
  if (times_s.empty())
    throw UsageError(fmt::format("the video window (start {} s, duration {} s) holds no time of the run, "
                                 "which was recorded from {} s to {} s",
                                 video.start_s, video.duration_s, first_s, last_s));
  return times_s;
}

VideoResult renderRecordedFrames(const SceneDef& scene, const Model& model, const std::vector<Frame>& frames,
                                 std::span<const double> times_s, const RecorderOutputs& outputs,
                                 const RendererOptions& options, const RunControl& control) {
  ProgressReport progress(control.progress, "render", static_cast<double>(times_s.size()), "frames/s");
  ReportPreview preview(mooringSiteOf(model));
  for (const double t_s : times_s) preview.add(frameAt(frames, t_s));
  VideoResult video;
  video.painter = makePainter(scene, model, frames.front(), std::move(preview), options);
  VideoRecorder recorder(
      *video.painter.painter, outputs, [&control] { return control.stepStops(); },
      [&progress](int written) { progress.update(written); });
  for (const double t_s : times_s)
    if (!recorder.addFrame(frameAt(frames, t_s))) break;
  video.recording = recorder.finish();
  progress.finish();
  return video;
}

}  // namespace buoysim::study
