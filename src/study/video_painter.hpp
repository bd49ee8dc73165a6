// What draws a video's frames: the 3-D view alone, or (video.layout: report) the compositor
// with its panels. Both after the preview pass over the video window (report/report_preview),
// which tells the camera where the buoy goes and the plan view its watch circle, gives the
// rope's colour scale the largest tension it must hold (study/video_colour_scale), and fixes
// the report panels' trace and axes.
#pragma once

#include <memory>

#include "core/frame.hpp"
#include "core/model/model.hpp"
#include "render/frame_renderer.hpp"
#include "render/video_recorder.hpp"
#include "report/report_preview.hpp"
#include "scene/scene_def.hpp"
#include "study/video_colour_scale.hpp"

namespace buoysim::study {

struct Painter {
  std::unique_ptr<FramePainter> painter;
  const FrameRenderer* view = nullptr;  // the 3-D part, for the summary
  VideoColourScale colourScale;
};

// reference: the frame that fixes the framing (the static equilibrium, or a recorded run's
// first frame); preview: the frames the video will show.
Painter makePainter(const SceneDef& scene, const Model& model, const Frame& reference, ReportPreview preview,
                    RendererOptions options);

}  // namespace buoysim::study
