// How figures and titles write a horizontal direction: from +X towards +Y, where the water
// goes (MODEL.md "Three dimensions"), in [0, 360), one decimal at most, with a degree sign.
#pragma once

#include <string>

namespace buoysim {

// Into [0, 360), as a direction is written.
double normalisedDegrees(double degrees);
// "47°", "22.6°", "0°" (359.95° and up round to 0°).
std::string degreesText(double degrees);

}  // namespace buoysim
