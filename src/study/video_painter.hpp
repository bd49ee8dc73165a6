// What draws a video's frames: the 3-D view alone, or (video.layout: report) the compositor
// with its panels. Both after the preview pass over the video window (report/report_preview),
// which tells the camera where the buoy goes and the plan view its watch circle, and fixes
// the report panels' trace and axes.
#pragma once

#include <memory>

#include "core/frame.hpp"
#include "core/model/model.hpp"
#include "render/frame_renderer.hpp"
#include "render/video_recorder.hpp"
#include "report/report_preview.hpp"
#include "scene/scene_def.hpp"

namespace buoysim::study {

struct Painter {
  std::unique_ptr<FramePainter> painter;
  const FrameRenderer* view = nullptr;  // the 3-D part, for the summary
};

// reference: the frame that fixes the framing and the automatic tension scale (the static
// equilibrium, or a recorded run's first frame).
Painter makePainter(const SceneDef& scene, const Model& model, const Frame& reference, ReportPreview preview,
                    RendererOptions options);

}  // namespace buoysim::study
