#include "report/report_compositor.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <span>
#include <utility>

#include "analysis/time_window.hpp"

namespace buoysim {

namespace {

RenderSettings viewPart(const RenderSettings& frame, const ReportSplit& split) {
  RenderSettings view = frame;
  view.width_px = split.view_px;
  view.height_px = split.height_px;
  return view;
}

ReportPanelsDef panelsDef(const ReportSplit& split, const Model& model, const ReportPreview& preview,
                          const ProfilePlane& plane, bool fairleadTop) {
  ReportPanelsDef def;
  if (fairleadTop) {
    def.topLabel = "Fairlead";
    def.traceTitle = "Tension at the fairlead";
  }
  def.width_px = split.panels_px;
  def.height_px = split.height_px;
  def.arrangement = PanelArrangement::Stacked;
  def.waterDepth_m = model.ocean.depth_m();
  def.profileXLabel = profileHorizontalOf(plane).axisLabel;
  if (!preview.empty()) {
    def.x_m = preview.along_m();
    def.tension_kN = preview.tension_kN();
    def.planEast_m = preview.planEast_m();
    def.planNorth_m = preview.planNorth_m();
    // One frame has no time span: the trace panel then fits its own (drawableRange).
    if (preview.time_s().back() > preview.time_s().front())
      def.time_s = AxisRange{preview.time_s().front(), preview.time_s().back()};
  }
  return def;
}

}  // namespace

ReportSplit reportSplit(const RenderSettings& frame, double panelFraction) {
  ReportSplit split;
  const int width_px = evenPixels(frame.width_px);
  split.height_px = evenPixels(frame.height_px);
  split.panels_px = evenPixels(static_cast<int>(std::lround(width_px * panelFraction)));
  split.view_px = width_px - split.panels_px;
  return split;
}

ReportCompositor::ReportCompositor(const Model& model, const RenderSettings& frame, double panelFraction,
                                   const std::string& title, const Frame& reference, ReportPreview preview,
                                   const RendererOptions& options)
    : split_(reportSplit(frame, panelFraction)),
      view_(model, viewPart(frame, split_), title, reference, options),
      preview_(std::move(preview)),
      plane_(preview_.plane()),
      panels_(panelsDef(split_, model, preview_, plane_, options.fairleadTop || model.prescribedTop())),
      clumpNodes_(model.clumpNodes()),
      image_(split_.view_px + split_.panels_px, split_.height_px) {}

const RgbaImage& ReportCompositor::render(const Frame& frame) {
  // The panels are drawn on this thread while llvmpipe's threads rasterize the 3-D view.
  view_.draw(frame);
  along_m_ = planeCoordinates(plane_, frame.nodeX_m, frame.nodeY_m).along_m;
  envelope_.include(along_m_, frame.nodeZ_m);
  ReportPanelFrame panelFrame;
  panelFrame.time_s = frame.time_s;
  panelFrame.nodeX_m = along_m_;
  panelFrame.nodeZ_down_m = frame.nodeZ_m;
  panelFrame.envelopeSoFar = &envelope_;
  panelFrame.clumpNodes = clumpNodes_;
  panelFrame.traceTime_s = preview_.time_s();
  panelFrame.traceTopTension_N = preview_.topTension_N();
  const std::vector<double>& previewTimes_s = preview_.time_s();
  PlanInsetFrame plan;
  plan.nodeX_m = frame.nodeX_m;
  plan.nodeY_m = frame.nodeY_m;
  plan.trackX_m = preview_.buoyX_m();
  plan.trackY_m = preview_.buoyY_m();
  plan.trackNow = static_cast<std::size_t>(
      std::upper_bound(previewTimes_s.begin(), previewTimes_s.end(), frame.time_s + kTimeTolerance_s) - previewTimes_s.begin());
  plan.anchorX_m = plane_.anchorX_m;
  plan.anchorY_m = plane_.anchorY_m;
  if (!preview_.empty()) panelFrame.plan = &plan;
  const std::size_t viewBytes = static_cast<std::size_t>(split_.view_px) * 4;
  panels_.draw(panelFrame, std::span<std::uint8_t>(image_.pixels).subspan(viewBytes),
               static_cast<int>(image_.rowBytes()), PixelLayout::Rgba8);

  const RgbaImage& view = view_.picture();
  for (int row = 0; row < image_.height; ++row)
    std::memcpy(image_.pixels.data() + row * image_.rowBytes(), view.pixels.data() + row * view.rowBytes(),
                view.rowBytes());
  return image_;
}

}  // namespace buoysim
