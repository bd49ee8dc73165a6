// The readouts drawn over each frame: the title, the sea state (H, T, current), the
// simulated time, the top tension, and the tension colour bar with its scale in kN.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>

#include "render/colormap.hpp"
#include "render/font_atlas.hpp"
#include "render/overlay_batch.hpp"

namespace buoysim {

struct HudReadings {
  std::string title;
  double time_s = 0.0;
  double waveHeight_m = 0.0;
  double wavePeriod_s = 0.0;
  bool irregularSea = false;       // then the heights and periods are H_s and T_p
  double waveDirection_deg = 0.0;  // towards, from north (+X) clockwise seen from above
  double current_m_s = 0.0;          // at the surface
  double currentDirection_deg = 0.0;
  double wind_m_s = 0.0;             // at its reference height; 0: no wind line
  double windHeight_m = 0.0;         // that height, for a profile that grows with it; 0: uniform
  double windDirection_deg = 0.0;    // towards, as the current's
  double topTension_N = 0.0;
  std::optional<double> tilt_deg;  // a spar's, shown beside the top tension
  double metresPerPixel = 0.0;  // > 0: draw a scale bar (the side and plan views, where the scale is uniform)
  bool northUp = false;         // the plan view: the scale bar says which way north is
  std::string planLegend;       // the plan view: what its marks on the water are, after the scale bar
};

struct PixelRect {
  float x0, y0, x1, y1;  // top-left and bottom-right, pixels from the top-left corner
};

class HudOverlay {
 public:
  // Text sizes follow the picture height, so the layout looks the same at 720p and 1080p.
  HudOverlay(int width_px, int height_px, const TensionScale& scale, const std::filesystem::path& fontDirectory);

  // Fills `batch` with this frame's overlay.
  void build(const HudReadings& readings, OverlayBatch& batch) const;
  void bindFont(int textureUnit) const { font_.bind(textureUnit); }
  // Where the colour bar's gradient is drawn (low tension at the bottom).
  const PixelRect& colourBar() const { return colourBar_; }

 private:
  void buildScaleBar(const HudReadings& readings, OverlayBatch& batch) const;
  float textWithShadow(int face, float x_px, float baseline_px, const std::string& text, OverlayBatch& batch) const;

  int width_px_;
  int height_px_;
  float unit_px_;  // 1/720 of the height
  TensionScale scale_;
  FontAtlas font_;
  PixelRect colourBar_{};
};

}  // namespace buoysim
