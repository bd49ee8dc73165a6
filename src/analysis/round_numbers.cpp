#include "analysis/round_numbers.hpp"

#include <cmath>
#include <initializer_list>

namespace buoysim {

double roundNumberAtMost(double value) {
  if (!(value > 0.0) || !std::isfinite(value)) return 0.0;
  const double decade = std::pow(10.0, std::floor(std::log10(value)));
  double length = decade;
  for (const double factor : {2.0, 5.0})
    if (factor * decade <= value) length = factor * decade;
  return length;
}

double roundNumberAtLeast(double value, bool withTwoAndAHalf) {
  if (!(value > 0.0) || !std::isfinite(value)) return 0.0;
  const double decade = std::pow(10.0, std::floor(std::log10(value)));
  for (const double factor : {1.0, 2.0, 2.5, 5.0}) {
    if (factor == 2.5 && !withTwoAndAHalf) continue;
    if (factor * decade >= value) return factor * decade;
  }
  return 10.0 * decade;
}

}  // namespace buoysim
