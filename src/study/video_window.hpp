// The ways a video is drawn, shared by `render`, `run`, `render --nodes/--moordyn` and
// Python's buoysim.render: a scene's video window simulated in memory from its statics, the
// same window drawn from a recorded run's frames as they come (`run`), and a recording's
// frames (interpolated at the video's times). Each after the preview pass over the window
// (study/video_painter), which asks control.stopAsked; the frames ask control.stepStops
// after each, except beside a recorded run, whose samples ask it.
#pragma once

#include <span>
#include <vector>

#include "core/frame.hpp"
#include "core/model/model.hpp"
#include "core/simulation.hpp"
#include "render/frame_renderer.hpp"
#include "render/video_recorder.hpp"
#include "scene/scene_def.hpp"
#include "study/recorded_run.hpp"
#include "study/run_control.hpp"
#include "study/run_start.hpp"
#include "study/video_painter.hpp"

namespace buoysim::study {

struct VideoResult {
  Painter painter;             // for the front end's summary (its size, MSAA)
  SimulationResult run;        // the in-memory simulation (none for a recorded run)
  RecordingSummary recording;
};

// `render SCENE`: simulates through the last of times_s (videoFrameTimes) and draws each,
// its progress in frames ("render", frames/s); the result's run has the simulation's own wall
// time, without the drawing (study/consumer_clock).
VideoResult renderSimulatedWindow(const RunStart& start, const std::vector<double>& times_s,
                                  const RecorderOutputs& outputs, const RendererOptions& options,
                                  const RunControl& control);

// `run SCENE`: the video window drawn from the frames of a recorded run (study/recorded_run),
// as one of its consumers, which adds its colour scale to the run's summary.json
// ("video_colour_scale": study/video_colour_scale).
class VideoOfRun {
 public:
  VideoOfRun(const RunStart& start, std::vector<double> times_s, const RecorderOutputs& outputs,
             const RendererOptions& options, const RunControl& control);
  FrameConsumer consumer();
  // Commits the video (after the run); the result's run is the recorded run's.
  VideoResult finish(const SimulationResult& run);

 private:
  std::vector<double> times_s_;
  Painter painter_;
  VideoRecorder recorder_;
};

// The video's times within the scene's run (videoFrameTimes); throws UsageError when the video
// window holds none of them.
std::vector<double> simulatedVideoTimes(const SceneDef& scene);

// The video's times within a recording (the frames' first to last time); throws UsageError
// when the video window holds none of them.
std::vector<double> recordedVideoTimes(const VideoDef& video, const std::vector<Frame>& frames);

// `render --nodes`, `render --moordyn`, buoysim.render(run): draws frameAt(frames, t) for t in
// times_s, its progress in frames.
VideoResult renderRecordedFrames(const SceneDef& scene, const Model& model, const std::vector<Frame>& frames,
                                 std::span<const double> times_s, const RecorderOutputs& outputs,
                                 const RendererOptions& options, const RunControl& control);

}  // namespace buoysim::study
