// Live panels for the report video layout, drawn with PLplot (extcairo) into a pixel buffer
// the caller owns, one frame at a time: (a) the rope profile now over the envelope of the
// profiles so far, with a small plan view of the line inset where the line leaves room,
// (b) the top-tension trace with a cursor at the current time.
//
// One PLplot stream is kept for the life of a ReportPanels and reused with a new page per
// frame (about 3 ms per plot on this machine kind, see PLATFORM.md).
//
// THREAD SAFETY: PLplot is global state. The constructor, the destructor and draw() each
// take plplotMutex(), so they may be called from any thread, but panels (and figures) in
// several threads are drawn one at a time, never in parallel. A ReportPanels object itself
// must not be used from two threads at once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "plot/plan_inset.hpp"
#include "plot/plot_axes.hpp"
#include "plot/profile_drawing.hpp"
#include "analysis/profile_envelope.hpp"

namespace buoysim {

enum class PixelLayout {
  Rgba8,        // bytes R, G, B, A per pixel, straight (not premultiplied) alpha
  CairoArgb32,  // cairo's native ARGB32: a premultiplied 32-bit word, bytes B, G, R, A
                // on little-endian machines
};

enum class PanelArrangement {
  Stacked,     // profile above, trace below (a tall strip beside a 3-D view)
  SideBySide,  // profile left, trace right (a wide strip below a 3-D view)
};

struct ReportPanelsDef {
  int width_px = 640;
  int height_px = 720;
  PanelArrangement arrangement = PanelArrangement::Stacked;
  double waterDepth_m = 60.0;
  // The profile's horizontal axis: X, or the distance along its plane (profileHorizontalOf).
  std::string profileXLabel = kProfileXLabel;
  // Fixed axes keep the panels still from frame to frame; nullopt: fitted to each frame.
  std::optional<AxisRange> x_m;
  std::optional<AxisRange> tension_kN;
  std::optional<AxisRange> time_s;
  // The plan inset's extents (east = Y, north = X, over the whole video); without them
  // the profile panel has no inset.
  std::optional<AxisRange> planEast_m;
  std::optional<AxisRange> planNorth_m;
  std::string profileTitle = "Rope profile";     // the frame's time is appended
  std::string traceTitle = "Tension at the buoy";  // the current value is appended
  std::string topLabel = "Buoy";  // the top node's marker: "Fairlead" for a prescribed or coupled top
};

struct ReportPanelFrame {
  double time_s = 0.0;
  std::span<const double> nodeX_m;       // node 0 = buoy ... anchor: X, or s along the plane
  std::span<const double> nodeZ_down_m;  // Z positive down
  const ProfileEnvelope* envelopeSoFar = nullptr;  // may be null
  std::span<const std::size_t> clumpNodes;
  // The tension trace: samples after time_s (if any) are drawn muted, as what is to come.
  std::span<const double> traceTime_s;
  std::span<const double> traceTopTension_N;
  // The line seen from above, for the profile panel's plan inset; may be null.
  const PlanInsetFrame* plan = nullptr;
};

class ReportPanels {
 public:
  explicit ReportPanels(const ReportPanelsDef& def);
  ~ReportPanels();
  ReportPanels(const ReportPanels&) = delete;
  ReportPanels& operator=(const ReportPanels&) = delete;

  int width_px() const;
  int height_px() const;

  // Draws the frame over the whole width x height of pixels: height rows of strideBytes
  // bytes (>= 4 width), the first row at the top. Throws std::invalid_argument if the
  // buffer is too small or the frame's arrays disagree.
  void draw(const ReportPanelFrame& frame, std::span<std::uint8_t> pixels, int strideBytes,
            PixelLayout layout);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace buoysim
