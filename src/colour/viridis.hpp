// Viridis, matplotlib's perceptually uniform colour map, which brightens monotonically from
// dark purple (#440154) to yellow (#FDE725). Shared by the figures (plot/, PLplot) and the
// renderer (render/, OpenGL); it links neither, so both can use it.
#pragma once

#include <array>

namespace buoysim {

using RgbUnit = std::array<float, 3>;  // sRGB components in [0, 1], as GL takes them
using Rgb255 = std::array<int, 3>;     // sRGB components in 0 .. 255

// Both interpolate 9 samples, at s = 0, 1/8, ..., 1, linearly in sRGB; s is clamped to
// [0, 1] and NaN gives the first colour.
// matplotlib's samples: the renderer's colours.
RgbUnit viridisRgbUnit(double s);
// The samples rounded to 8 bits, interpolated and rounded again: the figures' colour map.
// Within one unit of 255 * viridisRgbUnit(s).
Rgb255 viridisRgb255(double s);

}  // namespace buoysim
