// The house style of every figure: page size, font, line widths and colours.
// White background, near-black axes, DejaVu Sans, the Okabe-Ito colour-blind-safe
// palette for families of runs; continuous quantities use viridis (plot/colour_scale.hpp).
#pragma once

#include <cstddef>

namespace buoysim {

// Every figure uses this family (DejaVu ships with Debian as fonts-dejavu-core).
inline constexpr const char* kFigureFontFamily = "DejaVu Sans";

struct Rgb {
  int r = 0;
  int g = 0;
  int b = 0;
};

struct FigureStyle {
  int width_px = 1600;               // raster size; vector outputs use the same geometry
  int height_px = 1000;
  double fontHeight_px = 21.0;       // tick labels, axis labels and legend text
  double titleScale = 1.25;          // title height relative to fontHeight_px
  double lineWidth = 3.0;            // data lines
  double axisLineWidth = 1.5;        // frame, ticks and grid use fractions of this

  // A style for a panel of another size: fonts and lines scale with the smaller side.
  static FigureStyle scaledTo(int width_px, int height_px);
};

// Fixed slots of PLplot's colour map 0, so legends can refer to colours by index.
namespace colour_slot {
inline constexpr int kBackground = 0;
inline constexpr int kInk = 1;          // axes, text
inline constexpr int kGrid = 2;
inline constexpr int kSea = 3;          // mean surface line
inline constexpr int kSeabedFill = 4;
inline constexpr int kSeabedLine = 5;
inline constexpr int kMuted = 6;        // secondary lines (e.g. the future of a trace)
inline constexpr int kReference = 7;    // the paper's values
inline constexpr int kWindow = 8;       // shaded analysis window
inline constexpr int kScratch = 9;      // re-set before each use (translucent fills)
inline constexpr int kBand = 10;        // a light tint of the first family colour
inline constexpr int kFamilyFirst = 11; // kFamilyCount family colours from here
inline constexpr int kFamilyCount = 7;
inline constexpr int kSlotCount = kFamilyFirst + kFamilyCount;
}  // namespace colour_slot

namespace palette {
inline constexpr Rgb kBackground{255, 255, 255};
inline constexpr Rgb kInk{34, 34, 34};
inline constexpr Rgb kGrid{222, 222, 222};
inline constexpr Rgb kSea{40, 110, 180};
inline constexpr Rgb kSeabedFill{226, 213, 180};
inline constexpr Rgb kSeabedLine{140, 110, 60};
inline constexpr Rgb kMuted{170, 170, 170};
inline constexpr Rgb kReference{213, 94, 0};     // Okabe-Ito vermillion
inline constexpr Rgb kWindow{236, 236, 236};
inline constexpr Rgb kBand{204, 226, 240};       // Okabe-Ito blue at 20 % on white

// Okabe-Ito colours in an order that keeps neighbours distinct; wraps after kFamilyCount.
Rgb family(std::size_t index);
// Colour-map slot of family member index.
int familySlot(std::size_t index);
}  // namespace palette

}  // namespace buoysim
