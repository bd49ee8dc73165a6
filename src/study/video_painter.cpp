#include "study/video_painter.hpp"

#include <fmt/core.h>

#include <string>
#include <utility>

#include "report/report_compositor.hpp"
#include "study/render_settings_from_scene.hpp"

namespace buoysim::app {

Painter makePainter(const SceneDef& scene, const Model& model, const Frame& reference, ReportPreview preview,
                    RendererOptions options) {
  const std::string title = scene.video.title.empty() ? scene.name : scene.video.title;
  options.buoyExtremes_m = preview.buoyExtremes_m();
  options.watchCircle = preview.watchCircle();
  options.fairleadTop = options.fairleadTop || model.prescribedTop();  // a fairlead marker, no buoy
  Painter result;
  const RenderSettings settings = study::renderSettingsFor(scene);
  if (scene.video.layout == VideoLayout::Report) {
    auto compositor = std::make_unique<ReportCompositor>(model, settings, scene.video.panel_fraction, title,
                                                         reference, std::move(preview), options);
    result.view = &compositor->view();
    result.painter = std::move(compositor);
  } else {
    auto renderer = std::make_unique<FrameRenderer>(model, settings, title, reference, options);
    result.view = renderer.get();
    result.painter = std::move(renderer);
  }
  return result;
}

void printVideoSummary(const SceneDef& scene, const RecorderOutputs& outputs, const Painter& painter,
                       const RecordingSummary& summary) {
  const std::string layout =
      scene.video.layout == VideoLayout::Report
          ? fmt::format(", report layout: 3-D view {}x{} + panels", painter.view->width(), painter.view->height())
          : std::string();
  fmt::print("rendered {} frames ({}x{}{}, {}x MSAA, {:g} fps = {:.1f} s of video): {:.1f} s drawing and encoding "
             "({:.1f} frames/s), {:.1f} s wall with the simulation\n",
             summary.frames, painter.painter->width(), painter.painter->height(), layout, painter.view->samples(),
             scene.video.fps, summary.frames / scene.video.fps, summary.renderTime_s, summary.framesPerSecond(),
             summary.wallTime_s);
  if (summary.interrupted) fmt::print("  interrupted: the video stops early but is complete and playable\n");
  if (!outputs.mp4.empty()) fmt::print("wrote {}\n", outputs.mp4.string());
  if (!outputs.pngDirectory.empty()) fmt::print("wrote {}/frame_*.png\n", outputs.pngDirectory.string());
}

}  // namespace buoysim::app
