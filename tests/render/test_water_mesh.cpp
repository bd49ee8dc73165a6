// The drawn sea is the physics' own Airy field: the grid follows the Ocean's surface
// particles, the waterline texture its elevation, and the grid stays moderate in size.
#include <gtest/gtest.h>

#include <algorithm>

#include "render/frame_renderer.hpp"
#include "render/water_mesh.hpp"
#include "render_fixtures.hpp"

namespace buoysim {
namespace {

class WaterMeshTest : public ::testing::Test {
 protected:
  Model model{test::paperModelDef()};
  SystemBounds bounds = systemBounds(model, test::syntheticFrame(model, 0.0));
  WaterMesh water{model.ocean, bounds};
};

TEST_F(WaterMeshTest, SurfaceFollowsTheOceansElevationNearTheSystem) {
  for (const double t_s : {30.0, 37.5}) {
    MeshData mesh;
    water.build(t_s, mesh);
    int checked = 0;
    for (const MeshVertex& v : mesh.vertices) {
      const double x = v.position[0];
      if (x < bounds.xMin_m || x > bounds.xMax_m) continue;
      // Lagrangian particles against the Eulerian elevation: equal to second order, k a^2.
      const double a = 0.5 * model.ocean.waveHeight_m();
      EXPECT_NEAR(v.position[1], model.ocean.elevation_m(x, 0.0, t_s), 2.0 * model.ocean.waveNumber_rad_m() * a * a + 1e-3);
      ++checked;
    }
    EXPECT_GT(checked, 50);
  }
}

TEST_F(WaterMeshTest, WaterlineSamplesAreTheOceansElevation) {
  std::vector<float> elevation_m;
  water.sampleElevation(42.0, elevation_m);
  ASSERT_EQ(elevation_m.size(), static_cast<std::size_t>(WaterMesh::kElevationSamples));
  const double x0 = water.sampledXMin_m(), x1 = water.sampledXMax_m();
  EXPECT_LE(x0, bounds.xMin_m);
  EXPECT_GE(x1, bounds.xMax_m);
  for (const int i : {0, 100, 511, WaterMesh::kElevationSamples - 1}) {
    const double x = x0 + (x1 - x0) * i / (WaterMesh::kElevationSamples - 1);
    EXPECT_NEAR(elevation_m[static_cast<std::size_t>(i)], model.ocean.elevation_m(x, 0.0, 42.0), 1e-6);
  }
}

TEST_F(WaterMeshTest, GridIsModerateAndFixed) {
  MeshData first, second;
  water.build(0.0, first);
  water.build(55.0, second);
  EXPECT_EQ(first.vertices.size(), second.vertices.size());
  EXPECT_EQ(first.indices, second.indices);
  // Sparse enough that llvmpipe is not geometry-bound (PLATFORM.md: 128x128 costs ~29 ms).
  EXPECT_LT(first.indices.size() / 3, 20000u);
  // Several rows across, not a strip of slivers.
  EXPECT_GE(water.rowCount(), 8);
}

TEST(GradedCoordinates, DenseInsideGrowingOutside) {
  const auto x = gradedCoordinates(-10.0, 10.0, 1.0, 1.5, 1000.0);
  EXPECT_TRUE(std::is_sorted(x.begin(), x.end()));
  EXPECT_DOUBLE_EQ(x.front(), -1000.0);
  EXPECT_DOUBLE_EQ(x.back(), 1000.0);
  EXPECT_EQ(std::count_if(x.begin(), x.end(), [](double v) { return v >= -10.0 && v <= 10.0; }), 21);
}

}  // namespace
}  // namespace buoysim
