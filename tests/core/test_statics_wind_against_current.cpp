// The statics of the worked example's mooring (scenes/harbour_entrance.yaml: the paper's 1 m x 4 m
// buoy on 45 m of 16 mm studless chain to a 2 t sinker in 15 m of water) where a wind towards
// 90 deg on the buoy's dry side nearly balances a 0.9 m/s ebb towards 270 deg on hull and chain:
// the chain lies streamed down-current on the frictionless bed and folds back under the buoy.
// The monotone iteration alone stalled there from 9 to 20 m/s (2.9-100 N left after 5000
// iterations); the pseudo-time flow that follows it (statics.cpp) must reach an equilibrium,
// checked by a balance that the solver does not compute: the horizontal forces on the whole
// mooring, each from its own formula, against the pull that the bed carries at the sinker.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "core/model/model.hpp"
#include "core/simulation.hpp"
#include "core/statics/statics.hpp"
#include "scene/scene_loader.hpp"

namespace buoysim {
namespace {

constexpr double kEbb_m_s = 0.9;

SceneDef windAgainstTheEbb(double wind_m_s) {
  return loadScene("scenes/harbour_entrance.yaml",
                   {"current.speed_m_s=" + std::to_string(kEbb_m_s), "current.direction_deg=270",
                    "wind.speed_m_s=" + std::to_string(wind_m_s), "wind.direction_deg=90"});
}

// The horizontal force on the whole mooring but the bed's hold of the sinker, along +Y (the
// wind's way; the ebb goes towards -Y): the wind on the dry hull and the current on the wet
// hull (eq. 27-28 with the wind, buoy_forces.cpp's header), Morison drag on every element over
// its stretched length (morison_drag.hpp), and the sinker's quadratic drag. The grounded nodes'
// bed force is vertical (no friction at rest), so this must be what the bed holds the sinker by.
double horizontalLoadAlongTheWind_N(const SceneDef& scene, double wind_m_s, const Frame& frame) {
  const ModelDef& def = scene.model;
  const double rho = def.water.density_kg_m3;
  const BuoyDef& buoy = def.buoy;
  const double draft_m = frame.buoyDraft_m;
  const double dry_m = buoy.height_m - draft_m;
  const double wind_N = 0.5 * def.wind.air_density_kg_m3 * buoy.drag_x * buoy.diameter_m * dry_m * wind_m_s * wind_m_s;
  const double hull_N = -0.5 * rho * buoy.drag_x * buoy.diameter_m * draft_m * kEbb_m_s * kEbb_m_s;
  const SegmentDef& chain = def.line.segments.at(0);
  const double normalFactor_kg_m2 = 0.5 * rho * chain.drag_normal * chain.diameter_m;
  const double axialFactor_kg_m2 = 0.5 * rho * chain.drag_axial * std::numbers::pi * chain.diameter_m;
  const Eigen::Vector3d water_m_s(0.0, -kEbb_m_s, 0.0);
  double chain_N = 0.0;
  for (size_t e = 0; e + 1 < frame.nodeX_m.size(); ++e) {
    const Eigen::Vector3d span_m(frame.nodeX_m[e + 1] - frame.nodeX_m[e], frame.nodeY_m[e + 1] - frame.nodeY_m[e],
                                 frame.nodeZ_m[e + 1] - frame.nodeZ_m[e]);
    const double length_m = span_m.norm();
    const Eigen::Vector3d t = span_m / length_m;
    const Eigen::Vector3d tangential_m_s = water_m_s.dot(t) * t;
    const Eigen::Vector3d normal_m_s = water_m_s - tangential_m_s;
    const Eigen::Vector3d drag_N = length_m * (normalFactor_kg_m2 * normal_m_s.norm() * normal_m_s +
                                               axialFactor_kg_m2 * tangential_m_s.norm() * tangential_m_s);
    chain_N += drag_N.y();
  }
  const double sinker_N = -0.5 * rho * def.anchor.drag * def.anchor.area_m2 * kEbb_m_s * kEbb_m_s;
  return wind_N + hull_N + chain_N + sinker_N;
}

class WindAgainstTheEbb : public ::testing::TestWithParam<double> {};

// 11-19 m/s: the 13-17 m/s of the README and the assessment's example, and a margin either side.
TEST_P(WindAgainstTheEbb, StaticsBalanceTheHorizontalForcesOnTheMooring) {
  const double wind_m_s = GetParam();
  const SceneDef scene = windAgainstTheEbb(wind_m_s);
  ASSERT_EQ(scene.model.wind.profile, WindProfileType::Uniform) << "the balance takes the wind speed at every height";
  ASSERT_EQ(scene.model.line.segments.size(), 1u);
  ASSERT_EQ(scene.model.line.segments[0].drag_model, DragModel::Morison);
  const Model model(scene.model);
  const StaticsResult statics = solveStatics(model);
  std::printf("wind %4.1f m/s: %s after %d iterations, residual %.2e N, buoy at y = %+.2f m, top tension %.1f N\n",
              wind_m_s, statics.converged ? "converged" : "NOT converged", statics.iterations, statics.residual_N,
              statics.frame.nodeY_m[0], statics.frame.topTension_N());
  ASSERT_TRUE(statics.converged) << statics.residual_N << " N after " << statics.iterations << " iterations";
  EXPECT_LE(statics.residual_N, statics.tolerance_N);
  const Frame& frame = statics.frame;
  EXPECT_LT(std::abs(frame.nodeX_m[0]), 1e-9) << "the wind and the ebb are in one vertical plane";
  // The wind's excess over the water's drag is what the chain on the bed must take up: the
  // buoy is near enough to the sinker that the chain cannot lie straight, at any of these winds.
  EXPECT_LT(std::abs(frame.nodeY_m[0]), 35.0);
  ASSERT_TRUE(statics.sinker.has_value());
  EXPECT_TRUE(statics.sinker->holds);
  const double load_N = horizontalLoadAlongTheWind_N(scene, wind_m_s, frame);
  std::printf("  horizontal load %.3f N, the bed's hold of the sinker %.3f N: off by %.1e N\n", load_N,
              statics.sinker->pull_N, std::abs(load_N) - statics.sinker->pull_N);
  // The bed holds the sinker against the load; 21 nodes each balanced to 1e-6 N.
  EXPECT_NEAR(std::abs(load_N), statics.sinker->pull_N, 1e-4) << "load " << load_N << " N";
  EXPECT_GT(statics.sinker->pull_N, 100.0) << "a balance of real forces, not of nothing";
}

INSTANTIATE_TEST_SUITE_P(Winds, WindAgainstTheEbb,
                         ::testing::Values(11.0, 12.0, 13.0, 14.0, 15.0, 16.0, 17.0, 18.0, 19.0),
                         [](const ::testing::TestParamInfo<double>& wind) {
                           return std::to_string(static_cast<int>(wind.param)) + "m_s";
                         });

// A true and stable equilibrium: the dynamics started from it, in the same calm water, stay
// where they are. The point where the monotone iteration stopped (2.9 N on each node of the
// buoy's leg) would move the buoy by metres in this time.
TEST(WindAgainstTheEbb, DynamicsStartedFromTheStaticsStayAtRest) {
  SceneDef scene = windAgainstTheEbb(15.0);
  scene.model.waves.type = WaveType::None;
  const Model model(scene.model);
  const StaticsResult statics = solveStatics(model);
  ASSERT_TRUE(statics.converged);
  SimulationDef simulation = scene.simulation;
  simulation.duration_s = 30.0;
  simulation.output_dt_s = 1.0;
  simulation.analysis_start_s = 0.0;
  double largestMove_m = 0.0;
  const SimulationResult result = simulate(model, simulation, statics.state, outputGrid(simulation), [&](const Frame& f) {
    for (size_t i = 0; i < f.nodeX_m.size(); ++i)
      largestMove_m = std::max(largestMove_m, std::hypot(f.nodeX_m[i] - statics.frame.nodeX_m[i],
                                                         f.nodeY_m[i] - statics.frame.nodeY_m[i],
                                                         f.nodeZ_m[i] - statics.frame.nodeZ_m[i]));
    return true;
  });
  ASSERT_EQ(result.status, RunStatus::Completed) << result.failure;
  std::printf("largest node move in %.0f s from the statics: %.3e m\n", simulation.duration_s, largestMove_m);
  EXPECT_LT(largestMove_m, 1e-3);
}

}  // namespace
}  // namespace buoysim
