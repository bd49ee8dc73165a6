// What the spar's tilt figures (tilt_figures.hpp, tilt_rose_figure.hpp) both take and write: the
// refusal of samples they cannot draw, and a tilt as the figures print it.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace buoysim {

// A series of samples beside the times (its name in the message, e.g. "freeboard").
struct NamedSeries {
  std::string_view name;
  std::span<const double> values;
};

// Throws std::invalid_argument, its message starting with figure, unless there are at least
// minimumSamples times, tilt and other hold one value per time, every time and value is finite,
// no tilt is negative, and the light's vertical divergence, when given, is in [0, 90] deg.
void checkTiltSamples(std::string_view figure, std::size_t minimumSamples, std::span<const double> time_s,
                      std::span<const double> tilt_deg, NamedSeries other, std::optional<double> lightDivergence_deg);

// Three significant figures and a degree sign: "3.39°", "13.9°", "10.0°".
std::string tiltDegreesText(double tilt_deg);

}  // namespace buoysim
