#include "plot/figure_style.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace buoysim {

FigureStyle FigureStyle::scaledTo(int width_px, int height_px) {
  const FigureStyle reference;
  const double scale = std::min(static_cast<double>(width_px) / reference.width_px,
                                static_cast<double>(height_px) / reference.height_px);
  FigureStyle style;
  style.width_px = width_px;
  style.height_px = height_px;
  // Small panels need relatively larger text to stay legible.
  const double textScale = std::clamp(std::sqrt(scale) * 1.05, 0.55, 1.5);
  style.fontHeight_px = reference.fontHeight_px * textScale;
  style.lineWidth = std::max(1.5, reference.lineWidth * textScale);
  style.axisLineWidth = std::max(1.0, reference.axisLineWidth * textScale);
  return style;
}

namespace palette {

Rgb family(std::size_t index) {
  static constexpr std::array<Rgb, colour_slot::kFamilyCount> kOkabeIto = {{
      {0, 114, 178},    // blue
      {230, 159, 0},    // orange
      {0, 158, 115},    // bluish green
      {204, 121, 167},  // reddish purple
      {86, 180, 233},   // sky blue
      {213, 94, 0},     // vermillion
      {0, 0, 0},        // black
  }};
  return kOkabeIto[index % kOkabeIto.size()];
}

int familySlot(std::size_t index) {
  return colour_slot::kFamilyFirst +
         static_cast<int>(index % static_cast<std::size_t>(colour_slot::kFamilyCount));
}

}  // namespace palette

}  // namespace buoysim
