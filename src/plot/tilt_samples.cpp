#include "plot/tilt_samples.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace buoysim {

void checkTiltSamples(std::string_view figure, std::size_t minimumSamples, std::span<const double> time_s,
                      std::span<const double> tilt_deg, NamedSeries other, std::optional<double> lightDivergence_deg) {
  const std::size_t n = time_s.size();
  if (n < minimumSamples || tilt_deg.size() != n || other.values.size() != n) {
    throw std::invalid_argument(fmt::format("{}: need >= {} times and one tilt and one {} per time ({} times, {} "
                                            "tilts, {} {} values)",
                                            figure, minimumSamples, other.name, n, tilt_deg.size(), other.values.size(),
                                            other.name));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(time_s[i]) || !std::isfinite(tilt_deg[i]) || !std::isfinite(other.values[i])) {
      throw std::invalid_argument(fmt::format("{}: sample {} is not finite", figure, i));
    }
    if (tilt_deg[i] < 0.0) throw std::invalid_argument(fmt::format("{}: the tilt of sample {} is negative", figure, i));
  }
  if (lightDivergence_deg && !(*lightDivergence_deg >= 0.0 && *lightDivergence_deg <= 90.0)) {
    throw std::invalid_argument(fmt::format("{}: the light's vertical divergence is not in [0, 90] deg", figure));
  }
}

std::string tiltDegreesText(double tilt_deg) { return fmt::format("{:#.3g}°", tilt_deg); }

}  // namespace buoysim
