#include "study/video_painter.hpp"

#include <string>
#include <utility>

#include "report/report_compositor.hpp"

namespace buoysim::study {

Painter makePainter(const SceneDef& scene, const Model& model, const Frame& reference, ReportPreview preview,
                    RendererOptions options) {
  const std::string title = scene.video.title.empty() ? scene.name : scene.video.title;
  options.buoyExtremes_m = preview.buoyExtremes_m();
  options.watchCircle = preview.watchCircle();
  options.fairleadTop = options.fairleadTop || model.prescribedTop();  // a fairlead marker, no buoy
  Painter result;
  if (scene.video.layout == VideoLayout::Report) {
    auto compositor = std::make_unique<ReportCompositor>(model, scene.video, scene.camera, title, reference,
                                                         std::move(preview), options);
    result.view = &compositor->view();
    result.painter = std::move(compositor);
  } else {
    auto renderer = std::make_unique<FrameRenderer>(model, scene.video, scene.camera, title, reference, options);
    result.view = renderer.get();
    result.painter = std::move(renderer);
  }
  return result;
}

}  // namespace buoysim::study
