// The report layout of a video frame (video.layout: report): the 3-D view on the left and,
// in a strip on the right, live PLplot panels (plot/report_panels.hpp) — the rope profile
// now over the envelope of the profiles drawn so far, in the vertical plane through the
// anchor and the buoy's mean position over the video window (the preview's), as the run's
// profile figures, and the top-tension trace of the
// whole video window with a cursor at the frame's time, the part still to come muted.
// The trace and the panels' axes come from a first pass (report_preview.hpp), so nothing
// in the panels rescales while the video plays.
//
// One compositor per thread: it owns an OpenGL context (FrameRenderer) and a PLplot
// stream (ReportPanels draws under plplotMutex()).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "core/model/model.hpp"
#include "analysis/profile_envelope.hpp"
#include "plot/report_panels.hpp"
#include "render/frame_painter.hpp"
#include "render/frame_renderer.hpp"
#include "render/render_settings.hpp"
#include "report/report_preview.hpp"

namespace buoysim {

// How the frame's width is shared: panels of panelFraction of the width (even, so that
// both parts suit yuv420p), the 3-D view the rest.
struct ReportSplit {
  int view_px = 0;
  int panels_px = 0;
  int height_px = 0;
};
ReportSplit reportSplit(const RenderSettings& frame, double panelFraction);

class ReportCompositor final : public FramePainter {
 public:
  // As FrameRenderer's for the whole frame (the 3-D view takes its share of the width),
  // plus the panels' share of the width (video.panel_fraction) and the preview of the video
  // window. Throws RenderError (the 3-D view) or std::invalid_argument / std::runtime_error
  // (the panels).
  ReportCompositor(const Model& model, const RenderSettings& frame, double panelFraction, const std::string& title,
                   const Frame& reference, ReportPreview preview, const RendererOptions& options = {});

  // The 3-D view of frame with the panels beside it; widens the envelope so far by frame.
  const RgbaImage& render(const Frame& frame) override;
  int width() const override { return image_.width; }
  int height() const override { return image_.height; }

  const FrameRenderer& view() const { return view_; }
  const ReportSplit& split() const { return split_; }
  const ProfilePlane& profilePlane() const { return plane_; }

 private:
  ReportSplit split_;
  FrameRenderer view_;
  ReportPreview preview_;
  ProfilePlane plane_;  // the profile panel's: through the anchor and the buoy's mean position
  ReportPanels panels_;
  ProfileEnvelope envelope_;
  std::vector<std::size_t> clumpNodes_;
  std::vector<double> along_m_;  // the frame's nodes along plane_
  RgbaImage image_;
};

}  // namespace buoysim
