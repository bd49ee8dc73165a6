// The two ways a video is drawn, shared by `render`, `render --nodes/--moordyn` and Python's
// buoysim.render: a scene's video window simulated in memory from its statics, and a recorded
// run's frames (interpolated at the video's times). Both after the preview pass over the
// window (study/video_painter), both stopping when stopRequested says so after a frame.
#pragma once

#include <functional>
#include <span>
#include <vector>

#include "core/frame.hpp"
#include "core/model/model.hpp"
#include "core/simulation.hpp"
#include "core/statics/statics.hpp"
#include "render/frame_renderer.hpp"
#include "render/video_recorder.hpp"
#include "scene/scene_def.hpp"
#include "study/video_painter.hpp"

namespace buoysim::study {

struct VideoResult {
  Painter painter;             // for printVideoSummary
  SimulationResult run;        // the in-memory simulation (none for a recorded run)
  RecordingSummary recording;
};

using StopRequested = std::function<bool()>;
using FramesWritten = std::function<void(int frames)>;

// `render SCENE`: simulates through the last of times_s (videoFrameTimes) and draws each.
// The preview pass asks previewStopRequested (a query that counts no frame), the frames
// stopRequested.
VideoResult renderSimulatedWindow(const SceneDef& scene, const Model& model, const StaticsResult& statics,
                                  const std::vector<double>& times_s, const RecorderOutputs& outputs,
                                  const RendererOptions& options, const StopRequested& previewStopRequested,
                                  const StopRequested& stopRequested, const FramesWritten& onFrame);

// The video's times within the scene's run (videoFrameTimes); throws UsageError when the video
// window holds none of them.
std::vector<double> simulatedVideoTimes(const SceneDef& scene);

// The video's times within a recording (the frames' first to last time); throws UsageError
// when the video window holds none of them.
std::vector<double> recordedVideoTimes(const VideoDef& video, const std::vector<Frame>& frames);

// A colour bar over the whole recorded run when the scene leaves it automatic (a simulation
// knows only its statics; a recording knows all its tensions).
void fitTensionScaleTo(VideoDef& video, const std::vector<Frame>& frames);

// `render --nodes`, `render --moordyn`, buoysim.render(run): draws frameAt(frames, t) for t in times_s.
VideoResult renderRecordedFrames(const SceneDef& scene, const Model& model, const std::vector<Frame>& frames,
                                 std::span<const double> times_s, const RecorderOutputs& outputs,
                                 const RendererOptions& options, const StopRequested& stopRequested,
                                 const FramesWritten& onFrame);

}  // namespace buoysim::study
