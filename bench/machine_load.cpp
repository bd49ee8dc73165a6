#include "machine_load.hpp"

#include <fmt/core.h>

#include <array>
#include <fstream>
#include <limits>
#include <thread>

namespace buoysim::bench {

namespace {

bool readLoads(std::array<double, 3>& loads) {
  std::ifstream in("/proc/loadavg");
  return static_cast<bool>(in >> loads[0] >> loads[1] >> loads[2]);
}

}  // namespace

std::string loadAverageText() {
  std::array<double, 3> loads{};
  if (!readLoads(loads)) return "unknown";
  return fmt::format("{:.2f} {:.2f} {:.2f} (1, 5, 15 min) on {} cores", loads[0], loads[1], loads[2],
                     std::thread::hardware_concurrency());
}

double oneMinuteLoad() {
  std::array<double, 3> loads{};
  return readLoads(loads) ? loads[0] : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace buoysim::bench
