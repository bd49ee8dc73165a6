// The cost of an irregular sea's kinematics (MODEL.md "Irregular seas"): the water velocity
// at the paper line's 41 nodes, per node and component, batched (what the dynamics calls:
// shared time phases, anchored series) against the plain per-point sums; and the renderer's
// elevation grid; and the interpolated kinematics (waves.kinematics_grid) on the same calls.
// Times are this process's CPU time (std::clock), so that other work on a
// shared machine does not inflate them. Prints numbers; asserts nothing.
//
//   build/bench_sea
#include <fmt/core.h>

#include <cmath>
#include <ctime>
#include <vector>

#include "core/sea/ocean.hpp"

namespace {

using namespace buoysim;
struct Clock {
  using time_point = std::clock_t;
  static time_point now() { return std::clock(); }
};

Ocean seaOf(int components, bool grid = false) {
  WaveDef waves;
  waves.type = WaveType::Jonswap;
  waves.height_m = 1.0;
  waves.period_s = 10.0;
  waves.spreading = 8.0;
  waves.components = components;
  waves.kinematics_grid = grid;
  return Ocean(WaterDef{}, waves, CurrentDef{});
}

// The paper's line at rest, moved a little between calls as an integrator's trial states are.
std::vector<Vec3> lineNodes(double t_s) {
  std::vector<Vec3> nodes;
  for (int i = 0; i <= 40; ++i)
    nodes.emplace_back(-40.0 + 1.2 * i + 0.3 * std::sin(0.6 * t_s + i), 0.05 * i, 3.0 + 1.4 * i + 0.2 * std::cos(0.6 * t_s));
  return nodes;
}

double seconds(Clock::time_point since) { return static_cast<double>(Clock::now() - since) / CLOCKS_PER_SEC; }

}  // namespace

int main() {
  fmt::print("water velocity at 41 nodes, per node and component (t advancing 0.02 s per call):\n");
  for (int components : {50, 100, 200, 400}) {
    const Ocean ocean = seaOf(components);
    const Ocean grid = seaOf(components, true);  // knots near the nodes (sea_knots.hpp)
    const int calls = 400000 / components;
    double sink = 0.0;
    // The batched call, as the dynamics makes it, on a sea of its own cache.
    auto timeBatched = [&](const Ocean& sea) {
      std::vector<Vec3> velocity(41);
      SeaCache cache;
      const auto start = Clock::now();
      for (int c = 0; c < calls; ++c) {
        const double t = 100.0 + 0.02 * c;
        const std::vector<Vec3> nodes = lineNodes(t);
        sea.waterVelocities_m_s(nodes, t, velocity, cache);
        sink += velocity[0].x();
      }
      return seconds(start);
    };
    const double batched_s = timeBatched(ocean);
    const auto start = Clock::now();
    for (int c = 0; c < calls; ++c) {
      const double t = 100.0 + 0.02 * c;
      for (const Vec3& p : lineNodes(t)) sink += ocean.velocity_m_s(p, t).x();
    }
    const double plain_s = seconds(start);
    const double grid_s = timeBatched(grid);
    const double per = 1e9 / (static_cast<double>(calls) * 41.0 * components);
    fmt::print("  N {:4d}  batched {:6.2f} ns  plain {:6.2f} ns  grid {:6.2f} ns  (a right-hand side's sea: {:6.1f} us "
               "batched, {:6.1f} us grid){}\n",
               components, batched_s * per, plain_s * per, grid_s * per, 1e6 * batched_s / calls, 1e6 * grid_s / calls,
               sink == 0.12345 ? " " : "");
  }
  fmt::print("\nelevation grid 256 x 256 for the renderer:\n");
  for (int components : {100, 200}) {
    const Ocean ocean = seaOf(components);
    std::vector<double> grid(256 * 256);
    const int frames = 20;
    const auto start = Clock::now();
    for (int f = 0; f < frames; ++f) ocean.elevationGrid_m(-100.0, 0.8, 256, -100.0, 0.8, 256, 0.033 * f, grid);
    fmt::print("  N {:4d}  {:6.2f} ms per frame\n", components, 1e3 * seconds(start) / frames);
  }
  return 0;
}
