// A compass beside a plan-view figure, north (+X) up and east (+Y) right as on a chart, with
// an arrow for where each of the waves, the current and the wind goes (MODEL.md "Three
// dimensions": bearings from +X towards +Y, the direction travelled towards). The watch
// circle and the tilt rose draw it below their legends. Requires plplotMutex() held for
// drawing, not for compassBox.
#pragma once

#include <cstddef>
#include <span>
#include <string>

#include "plot/plot_axes.hpp"

namespace buoysim {

struct CompassArrow {
  double towards_deg = 0.0;      // from +X towards +Y
  std::size_t familyColour = 0;  // palette::family index
  double length = 1.0;           // of the compass ring's radius
};

// The waves' and the current's arrows as the figures draw them; the current's is shorter, so
// that both show when they point alike, and the wind's lies between them.
inline constexpr std::size_t kCompassWaveColour = 1;     // family orange
inline constexpr std::size_t kCompassCurrentColour = 2;  // family bluish green
inline constexpr std::size_t kCompassWindColour = 4;     // family sky blue
inline constexpr double kCompassWaveLength = 1.0;
inline constexpr double kCompassCurrentLength = 0.72;
inline constexpr double kCompassWindLength = 0.86;

// The compass' square window, with room for the "E (+Y)" label on its right, beside frame and
// level with its bottom: at most 0.42 of the frame's height, within the page.
PageBox compassBox(const FigureStyle& style, const PageBox& frame);

// "Waves go towards", "Current goes towards", "Waves and current go towards", "Waves, current
// and wind go towards", ...: the heading of a compass with these arrows (at least one).
std::string compassHeading(bool waves, bool current, bool wind);

// The ring, its north-south and east-west lines and their labels, the arrows in the order
// given, and heading above the box.
void drawCompass(PlotStream& stream, const PageBox& box, std::span<const CompassArrow> arrows,
                 const std::string& heading);

}  // namespace buoysim
