// What every rope-profile plot shares: axes with X to the right and depth increasing
// downward, the sea surface and the seabed, the swept envelope band and clump markers.
// Requires plplotMutex() held.
#pragma once

#include <cstddef>
#include <span>
#include <string>

#include "plot/plot_axes.hpp"
#include "plot/plot_legend.hpp"
#include "plot/profile_envelope.hpp"

namespace buoysim {

inline constexpr const char* kProfileXLabel = "Horizontal distance from anchor X (m)";
inline constexpr const char* kProfileDepthLabel = "Depth Z (m, increasing downward)";

struct ProfileAxesRequest {
  std::string title;
  AxisRange dataX_m;        // extent of everything drawn in X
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
