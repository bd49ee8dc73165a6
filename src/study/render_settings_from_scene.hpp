// What a scene's video: and camera: blocks tell the renderer (RenderSettings: the picture,
// the colour scale, the camera), the recorder (its outputs and the encoder's settings) and
// the run (the frame times). The renderer itself knows no scene file.
#pragma once

#include <filesystem>
#include <vector>

#include "render/render_settings.hpp"
#include "render/video_recorder.hpp"
#include "scene/scene_def.hpp"

namespace buoysim::study {

// The picture of the video (or, with video.layout: report, of the whole frame: the 3-D view
// takes its share, report/report_compositor), its colour scale (none: automatic, when
// tension_max_N <= tension_min_N) and the camera.
RenderSettings renderSettingsFor(const VideoDef& video, const CameraDef& camera);
RenderSettings renderSettingsFor(const SceneDef& scene);

// output/<scene>/<scene>.mp4 and output/<scene>/frames/, as the scene's video block asks.
RecorderOutputs recorderOutputsFor(const SceneDef& scene, const std::filesystem::path& outputDirectory);

// The exact times of a scene's video frames: start + k / fps for as many frames as fit the
// video's duration (a negative duration runs to the end of the simulation), clipped to the
// simulated interval.
std::vector<double> videoFrameTimes(const VideoDef& video, double simulationDuration_s);

}  // namespace buoysim::study
