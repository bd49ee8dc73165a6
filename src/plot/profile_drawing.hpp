// What every rope-profile plot shares: axes with the horizontal distance from the anchor
// to the right (X, or the distance along the vertical plane the profile is drawn in) and
// depth increasing downward, the sea surface and the seabed, the swept envelope band and
// clump markers. Requires plplotMutex() held.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "analysis/profile_plane.hpp"
#include "plot/plot_axes.hpp"
#include "plot/plot_legend.hpp"
#include "analysis/profile_envelope.hpp"

namespace buoysim {

inline constexpr const char* kProfileXLabel = "Horizontal distance from anchor X (m)";
inline constexpr const char* kProfileDepthLabel = "Depth Z (m, increasing downward)";

// What a profile's horizontal coordinate is: X (the 2-D figures, the default), or s, the
// horizontal distance from the anchor along the vertical plane the profile is drawn in
// (analysis/profile_plane.hpp).
struct ProfileHorizontal {
  std::string axisLabel = kProfileXLabel;
  std::string columnPrefix = "x";  // of the CSV columns: x_m, x_min_m, ...; "s" in a plane

  std::string column(std::string_view suffix) const { return columnPrefix + std::string(suffix); }
};
// In the vertical plane along heading_deg (from +X towards +Y): "Horizontal distance from
// anchor along 47° (m)", columns s_m, s_min_m, ...
ProfileHorizontal profileHorizontalAlong(double heading_deg);
// A family of profiles each in its own run's plane, through the anchor and that buoy.
ProfileHorizontal profileHorizontalTowardsEachBuoy();
// X for a plane along +X (the 2-D figures, unchanged), else the distance along the plane.
ProfileHorizontal profileHorizontalOf(const ProfilePlane& plane);
// Of a family of profiles, each in its run's plane: the planes' one heading, or "towards
// each buoy" when they differ (X for none).
ProfileHorizontal profileHorizontalOf(std::span<const ProfilePlane> planes);

struct ProfileAxesRequest {
  std::string title;
  std::string xLabel = kProfileXLabel;  // ProfileHorizontal::axisLabel
  AxisRange dataX_m;        // extent of everything drawn horizontally
  AxisRange dataZ_down_m;   // extent in Z (positive down), before adding surface and seabed
  double waterDepth_m = 60.0;
  PageBox region;           // part of the page for frame and decorations
  double rightMargin_px = 0.0;  // room beside the frame (legend, colour bar)
  bool equalAspect = false;     // one metre the same length in X and Z on the page
};

// The axes of a profile plot: depth axis from just above the surface to below the seabed.
AxesSpec profileAxes(const FigureStyle& style, const ProfileAxesRequest& request);

// Page pixels per metre in X divided by those in Z for spec's frame and window.
double xPixelsPerZPixel(const FigureStyle& style, const AxesSpec& spec);

// The seabed band and line at Z = h and the mean surface at Z = 0, with labels.
void drawSeaAndSeabed(PlotStream& stream, const AxesSpec& spec, double waterDepth_m);

void drawEnvelopeBand(PlotStream& stream, const AxesSpec& spec, const ProfileEnvelope& envelope,
                      const Rgb& colour, double alpha);

// A marker at each listed node of a profile; nodes past the end are ignored.
void drawClumpMarkers(PlotStream& stream, std::span<const double> x_m,
                      std::span<const double> z_down_m, std::span<const std::size_t> nodes);
LegendEntry clumpLegendEntry(const std::string& label);

}  // namespace buoysim
