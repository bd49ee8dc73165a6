// The interpolated kinematics of an irregular sea (core/sea_knots.hpp) against the exact sums:
// the velocity along a moving line over many times between knots, its independence of the
// history of the calls, and a run's tension statistics against the exact sea's.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/model/model.hpp"
#include "core/sea/ocean.hpp"
#include "core/simulation.hpp"
#include "core/statics/statics.hpp"
#include "analysis/statistics.hpp"
#include "scene/scene_loader.hpp"

namespace buoysim {
namespace {

Ocean stormSea(bool grid, WaveKinematics rule) {
  WaveDef waves;
  waves.type = WaveType::Jonswap;
  waves.height_m = 3.0;
  waves.period_s = 9.0;
  waves.spreading = 8.0;
  waves.kinematics = rule;
  waves.kinematics_grid = grid;
  waves.ramp_s = 20.0;
  CurrentDef current;
  current.speed_m_s = 0.3;
  return Ocean(WaterDef{}, waves, current);
}

// A line of 41 nodes from near the surface to the seabed, swaying with time.
std::vector<Vec3> lineAt(double t_s) {
  std::vector<Vec3> nodes;
  for (int i = 0; i <= 40; ++i)
    nodes.emplace_back(30.0 - 0.7 * i + 0.8 * std::sin(0.7 * t_s + 0.1 * i), 0.2 * i + 0.3 * std::cos(0.5 * t_s),
                       -1.0 + 1.52 * i + 0.5 * std::sin(0.6 * t_s));
  return nodes;
}

TEST(SeaKnots, InterpolatedVelocitiesFollowTheExactSums) {
  for (WaveKinematics rule : {WaveKinematics::Wheeler, WaveKinematics::Clamp}) {
    const Ocean exact = stormSea(false, rule), grid = stormSea(true, rule);
    SeaCache cache;
    std::vector<Vec3> interpolated(41), reference(41);
    double squaredError = 0.0, squaredSpeed = 0.0, worst_m_s = 0.0;
    for (double t = 25.0; t < 85.0; t += 0.0173) {  // never on a knot for long
      const std::vector<Vec3> nodes = lineAt(t);
      grid.waterVelocities_m_s(nodes, t, interpolated, cache);
      for (size_t i = 0; i < nodes.size(); ++i) {
        reference[i] = exact.velocity_m_s(nodes[i], t);
        const double error_m_s = (interpolated[i] - reference[i]).norm();
        squaredError += error_m_s * error_m_s;
        squaredSpeed += (reference[i] - exact.current().velocity_m_s(nodes[i].z())).squaredNorm();
        worst_m_s = std::max(worst_m_s, error_m_s);
      }
    }
    // Measured: 5.5e-6 relative RMS, 3.0e-5 m/s at worst (of wave velocities up to ~1 m/s).
    EXPECT_LT(std::sqrt(squaredError / squaredSpeed), 2e-5) << "relative RMS error";
    EXPECT_LT(worst_m_s, 8e-5) << "worst error, m/s";
  }
}

TEST(SeaKnots, VelocitiesDependOnPositionAndTimeAloneNotOnTheCallHistory) {
  const Ocean grid = stormSea(true, WaveKinematics::Wheeler);
  const std::vector<Vec3> nodes = lineAt(40.0);
  std::vector<Vec3> fresh(41), travelled(41);
  SeaCache freshCache, travelledCache;
  grid.waterVelocities_m_s(nodes, 40.0, fresh, freshCache);
  for (double t : {10.0, 80.0, 39.9, 40.2, 12.0}) grid.waterVelocities_m_s(lineAt(t), t, travelled, travelledCache);
  grid.waterVelocities_m_s(nodes, 40.0, travelled, travelledCache);
  for (size_t i = 0; i < nodes.size(); ++i) EXPECT_EQ(fresh[i], travelled[i]) << "node " << i;
}

// The paper's buoy in a 200-component JONSWAP sea: the top tension's statistics with the
// kinematics grid against the exact sums. Measured (300 s): mean 1.2e-6, max 1.1e-5, min
// 3.2e-4, std 4.4e-6 relative; the minimum is the touchiest statistic of the run, whose
// integrator error at the scene's tolerance is of the order of 1e-3 (bench_simulation).
TEST(SeaKnots, RunStatisticsMatchTheExactSea) {
  auto statisticsOf = [](bool grid) {
    const SceneDef scene = loadScene(
        "scenes/paper.yaml", {"waves={type: jonswap, height_m: 1, period_s: 10, kinematics_grid: " +
                                  std::string(grid ? "true" : "false") + "}",
                              "simulation.duration_s=300"});
    const Model model(scene.model);
    const StaticsResult statics = solveStatics(model);
    RunningStatistics top_N;
    const SimulationResult result =
        simulate(model, scene.simulation, statics.state, outputGrid(scene.simulation), [&](const Frame& frame) {
          if (frame.time_s >= scene.simulation.analysis_start_s - 1e-9) top_N.add(frame.topTension_N());
          return true;
        });
    EXPECT_EQ(result.status, RunStatus::Completed) << result.failure;
    return top_N;
  };
  const RunningStatistics exact = statisticsOf(false), grid = statisticsOf(true);
  EXPECT_NEAR(grid.mean(), exact.mean(), 2e-5 * exact.mean());
  EXPECT_NEAR(grid.max(), exact.max(), 1e-4 * exact.max());
  EXPECT_NEAR(grid.min(), exact.min(), 8e-4 * exact.min());
  EXPECT_NEAR(grid.standardDeviation(), exact.standardDeviation(), 5e-5 * exact.standardDeviation());
}

}  // namespace
}  // namespace buoysim
