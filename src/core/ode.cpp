#include "ode.hpp"

#include <cmath>

namespace buoysim {

void checkIntegrateArguments(const std::string& prefix, int dimension, double t0_s, std::span<const double> y0,
                             std::span<const double> outputTimes_s) {
  if (y0.size() != static_cast<size_t>(dimension))
    throw std::invalid_argument(prefix + "y0 has " + std::to_string(y0.size()) + " entries, the problem " +
                                std::to_string(dimension));
  bool finite = std::isfinite(t0_s);
  for (double value : y0) finite = finite && std::isfinite(value);
  if (!finite) throw std::invalid_argument(prefix + "the initial time and state must be finite");
  for (size_t i = 0; i < outputTimes_s.size(); ++i) {
    const double tOut = outputTimes_s[i];
    if (!std::isfinite(tOut) || tOut < t0_s || (i > 0 && tOut < outputTimes_s[i - 1]))
      throw std::invalid_argument(prefix + "output times must be finite, >= t0 and non-decreasing");
  }
}

std::optional<size_t> reportOutputsAtStart(double t0_s, std::span<const double> y0,
                                           std::span<const double> outputTimes_s, const OutputCallback& onOutput) {
  size_t next = 0;
  while (next < outputTimes_s.size() && outputTimes_s[next] == t0_s) {
    if (onOutput && !onOutput(t0_s, y0)) return std::nullopt;
    ++next;
  }
  return next;
}

}  // namespace buoysim
