#include "study/video_painter.hpp"

#include <string>
#include <utility>

#include "report/report_compositor.hpp"
#include "study/render_settings_from_scene.hpp"

namespace buoysim::study {

Painter makePainter(const SceneDef& scene, const Model& model, const Frame& reference, ReportPreview preview,
                    RendererOptions options) {
  const std::string title = scene.video.title.empty() ? scene.name : scene.video.title;
  options.buoyExtremes_m = preview.buoyExtremes_m();
  options.watchCircle = preview.watchCircle();
  options.fairleadTop = options.fairleadTop || model.prescribedTop();  // a fairlead marker, no buoy
  Painter result;
  RenderSettings settings = study::renderSettingsFor(scene);
  result.colourScale = videoColourScale(settings.tensionScale, preview.largestTension_N());
  settings.tensionScale = result.colourScale.range;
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

}  // namespace buoysim::study
