#include "plot/direction_text.hpp"

#include <cmath>
#include <cstdio>

namespace buoysim {

double normalisedDegrees(double degrees) {
  const double wrapped = std::fmod(degrees, 360.0);
  const double positive = wrapped < 0.0 ? wrapped + 360.0 : wrapped;
  return positive >= 360.0 ? 0.0 : positive;
}

std::string degreesText(double degrees) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", normalisedDegrees(degrees));
  std::string label(text);
  if (label.ends_with(".0")) label.resize(label.size() - 2);
  if (label == "360") label = "0";  // 359.95 and up
  return label + "°";
}

}  // namespace buoysim
