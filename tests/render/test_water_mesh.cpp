// The drawn sea is the field the renderer is given: the patch's texels hold the surface its
// waves' particles make (a Gerstner wave for a regular one) with the simulation's mean
// level, its slopes, and the simulated elevation at a hull's waterline; they resolve the
// sea's shorter waves and sample a 2-D field; the plan view's grid stays moderate and fixed,
// and the side view's section follows the drawn surface along its cut.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/frame_renderer.hpp"
#include "render/surface_patch.hpp"
#include "render/water_mesh.hpp"
#include "render_fixtures.hpp"

namespace buoysim {
namespace {

class WaterMeshTest : public ::testing::Test {
 protected:
  Model model{test::paperModelDef()};
  SurfaceField field = oceanSurface(model.ocean);
  SystemBounds bounds = systemBounds(model, test::syntheticFrame(model, 0.0), field.amplitude_m);
  SurfacePatch patch{field, bounds};
  WaterMesh water{patch, field.dominantWavelength_m};

  // Physics (X, Y) of texel (i, j).
  Eigen::Vector2d texelPoint(int i, int j) const {
    return patch.origin_m() + patch.spacing_m() * Eigen::Vector2d(i, j);
  }
  const float* texel(int i, int j) const {
    return patch.surfaceLevels().front().data() + SurfacePatch::kChannels * (j * patch.size() + i);
  }
};

// The paper's regular wave drawn by its particles (Gerstner's wave, test::gerstnerElevation_m),
// raised by the mean level k a^2 coth(kh) / 2 its crowding under the crests lowers.
TEST_F(WaterMeshTest, PatchHoldsTheWaveParticlesSurfaceAndItsSlopes) {
  const double k = model.ocean.waveNumber_rad_m(), omega = model.ocean.angularFrequency_rad_s();
  const double coth = 1.0 / std::tanh(k * model.ocean.depth_m());
  for (const double t_s : {42.0, 47.5}) {
    patch.advance(t_s);
    const int n = patch.size();
    ASSERT_EQ(patch.surfaceLevels().front().size(), static_cast<std::size_t>(SurfacePatch::kChannels * n * n));
    const double a = model.ocean.amplitude_m(t_s);
    const auto drawn = [&](double x_m) {
      return test::gerstnerElevation_m(a, k, omega, coth, x_m, t_s, 0.5 * k * a * a * coth);
    };
    for (const auto& [i, j] : {std::pair{0, 0}, {17, 40}, {n / 2, n / 2}, {n - 2, 3}, {n - 1, n - 1}}) {
      const Eigen::Vector2d at = texelPoint(i, j);
      // Between the labels the particles' displacement is interpolated: within a
      // hundredth of the amplitude.
      EXPECT_NEAR(texel(i, j)[0], drawn(at.x()), 0.01 * a) << "texel " << i << ", " << j;
      const double h = 1e-3;
      const double slope = (drawn(at.x() + h) - drawn(at.x() - h)) / (2 * h);
      // Central differences of texels a twelfth of a wavelength apart; one-sided at the edges.
      const bool edge = i == 0 || i == n - 1;
      EXPECT_NEAR(texel(i, j)[1], slope, (edge ? 0.35 : 0.08) * a * k) << "texel " << i << ", " << j;
      EXPECT_NEAR(texel(i, j)[2], 0.0, 1e-6) << "the waves are long-crested along +X";
      EXPECT_FLOAT_EQ(texel(i, j)[3], texel(i, j)[1] * texel(i, j)[1] + texel(i, j)[2] * texel(i, j)[2]);
    }
  }
}

// Where a hull cuts the surface the drawn sea passes through the simulated elevation (read
// as the shaders read it), whatever the two readings of the waves differ by there; a
// wavelength away it is the waves' own.
TEST_F(WaterMeshTest, PatchHoldsTheHullsWaterlineOnTheSimulatedElevation) {
  const double t_s = 44.0, x_m = 51.3, y_m = 2.2;
  patch.advance(t_s);
  const double free_m = patch.drawnElevation_m(x_m, y_m), far_m = patch.drawnElevation_m(x_m - 150.0, y_m);
  const double simulated_m = model.ocean.elevation_m(x_m, y_m, t_s) + 0.3;  // made far off, to tell
  patch.advance(t_s, SurfacePatch::Waterline{x_m, y_m, simulated_m});
  EXPECT_NEAR(patch.drawnElevation_m(x_m, y_m), simulated_m, 1e-5);
  EXPECT_GT(std::abs(free_m - simulated_m), 0.25);
  EXPECT_FLOAT_EQ(static_cast<float>(patch.drawnElevation_m(x_m - 150.0, y_m)), static_cast<float>(far_m));
}

TEST_F(WaterMeshTest, PatchCoversTheSystemAndResolvesTheWave) {
  const double side_m = patch.spacing_m() * (patch.size() - 1);
  EXPECT_LE(patch.origin_m().x(), bounds.min_m.x());
  EXPECT_LE(patch.origin_m().y(), bounds.min_m.z());
  EXPECT_GE(patch.origin_m().x() + side_m, bounds.max_m.x());
  EXPECT_GE(patch.origin_m().y() + side_m, bounds.max_m.z());
  EXPECT_LE(patch.spacing_m(), model.ocean.wavelength_m() / 10.0);
  EXPECT_GE(side_m, 4.0 * model.ocean.wavelength_m()) << "several waves around the system";
  // Texture coordinates: texel (0, 0)'s centre at half a texel, the last one's at 1 - half.
  const Eigen::Vector2f first = patch.origin_m().cast<float>().cwiseProduct(patch.uvScale()) + patch.uvOffset();
  const Eigen::Vector2f last =
      (patch.origin_m() + Eigen::Vector2d::Constant(side_m)).cast<float>().cwiseProduct(patch.uvScale()) +
      patch.uvOffset();
  EXPECT_NEAR(first.x(), 0.5f / static_cast<float>(patch.size()), 1e-5f);
  EXPECT_NEAR(last.y(), 1.0f - 0.5f / static_cast<float>(patch.size()), 1e-5f);
}

// An irregular sea's texels resolve its waves down to an eighth of the dominant wavelength,
// the crests' relief near a camera; shorter ones are left to the shading's roughness.
TEST(SurfacePatch, AStormsTexelsResolveItsShorterWaves) {
  const Model model(test::stormModelDef());
  const SurfaceField field = oceanSurface(model.ocean);
  const SurfacePatch patch(field, systemBounds(model, test::syntheticFrame(model, 0.0), field.amplitude_m));
  EXPECT_LE(patch.spacing_m(), model.ocean.wavelength_m() / 32.0 * std::sqrt(2.0));
  EXPECT_EQ(patch.size(), SurfacePatch::kMaxSize);
  EXPECT_GT(patch.unresolvedSlopeVariance(), 0.0);
  EXPECT_GT(patch.resolvedSlopeVariance(), 4.0 * patch.unresolvedSlopeVariance());
}

// A sea travelling towards +Y (east), given as a callable alone, is sampled as such: the
// renderer takes any 2-D field (lifted as it is, without its particles' displacement).
TEST_F(WaterMeshTest, PatchSamplesATwoDimensionalField) {
  const double k = 2.0 * std::numbers::pi / 40.0;
  SurfaceField eastward;
  eastward.elevation_m = [k](double /*x_m*/, double y_m, double t_s) { return 0.4 * std::cos(k * y_m - 0.9 * t_s); };
  eastward.dominantWavelength_m = 40.0;
  eastward.amplitude_m = 0.4;
  SurfacePatch east(eastward, bounds);
  east.advance(3.0);
  const std::vector<float>& texels = east.surfaceLevels().front();
  const int n = east.size();
  const auto at = [&](int i, int j, int channel) { return texels[SurfacePatch::kChannels * (j * n + i) + channel]; };
  float largestAcross = 0.0f, largestAlong = 0.0f;
  for (int j = 1; j + 1 < n; j += 7) {
    for (int i = 1; i + 1 < n; i += 5) {
      EXPECT_FLOAT_EQ(at(i, j, 0), at(0, j, 0)) << "no change along X";
      EXPECT_NEAR(at(i, j, 1), 0.0f, 1e-9f);
      largestAcross = std::max(largestAcross, std::abs(at(i, j, 2)));
      largestAlong = std::max(largestAlong, std::abs(at(i, j, 0) - at(i, 0, 0)));
    }
  }
  EXPECT_NEAR(largestAcross, 0.4 * k, 0.05 * 0.4 * k) << "the slope along Y";
  EXPECT_GT(largestAlong, 0.6f) << "the elevation varies along Y";
  EXPECT_TRUE(std::all_of(east.foamLevels().front().begin(), east.foamLevels().front().end(),
                          [](std::uint8_t foam) { return foam == 0; }));
}

TEST_F(WaterMeshTest, CalmSeaIsFlat) {
  SurfaceField calm;
  calm.elevation_m = [](double, double, double) { return 0.0; };
  SurfacePatch flat(calm, bounds);
  flat.advance(10.0, SurfacePatch::Waterline{55.0, 0.0, 0.0});
  EXPECT_EQ(flat.size(), SurfacePatch::kMinSize);
  for (const auto& level : flat.surfaceLevels())
    EXPECT_TRUE(std::all_of(level.begin(), level.end(), [](float v) { return v == 0.0f; }));
}

TEST_F(WaterMeshTest, PlanGridIsModerateFixedAndReachesTheHorizon) {
  WaterGrid first, second;
  water.build(first);
  water.build(second);
  EXPECT_EQ(first.vertices.size(), second.vertices.size());
  EXPECT_EQ(first.indices, second.indices);
  // Sparse enough that llvmpipe is not geometry-bound (PLATFORM.md: 128x128 costs ~29 ms).
  EXPECT_LT(first.indices.size() / 3, 20000u);
  // Several rows across, not a strip of slivers.
  EXPECT_GE(water.rowCount(), 8);
  float nearest = 1e9f, farthest = 0.0f, widestNearCell = 0.0f;
  for (const WaterVertex& v : first.vertices) {
    farthest = std::max(farthest, std::abs(v.x_m));
    nearest = std::min(nearest, std::abs(v.x_m - bounds.centre_m().x()));
  }
  EXPECT_GT(farthest, 1e6f) << "its edge lies on the horizon";
  // Over the system, a wavelength keeps at least 8 vertices, and they know their cells.
  for (std::size_t i = 0; i + 1 < static_cast<std::size_t>(water.columnCount()); ++i) {
    const float x0 = first.vertices[i].x_m, x1 = first.vertices[i + 1].x_m;
    if (x0 >= bounds.min_m.x() && x1 <= bounds.max_m.x()) {
      widestNearCell = std::max(widestNearCell, x1 - x0);
      EXPECT_GE(first.vertices[i].cell_m, x1 - x0 - 1e-3f);
    }
  }
  EXPECT_GT(widestNearCell, 0.0f);
  EXPECT_LE(widestNearCell, model.ocean.wavelength_m() / 8.0 + 1e-3);
  EXPECT_LT(nearest, 1e3f);
}

TEST_F(WaterMeshTest, SectionFollowsTheDrawnSurfaceAlongItsCut) {
  patch.advance(61.0);
  MeshData section;
  water.buildSection(model.ocean.depth_m(), -20.0, 80.0, -40.0, -100.0f, section);
  int tops = 0;
  for (std::size_t v = 0; v < section.vertices.size(); v += 9) {  // the first of each column's 9
    const MeshVertex& top = section.vertices[v];
    EXPECT_NEAR(top.position[1], patch.drawnElevation_m(top.position[0], 0.0), 1e-5);
    EXPECT_NEAR(top.position[1], model.ocean.elevation_m(top.position[0], 0.0, 61.0), 0.05) << "the waves' own";
    EXPECT_EQ(top.position[2], -100.0f);
    ++tops;
  }
  EXPECT_EQ(tops, 65);
  // Down to 1.5 depths below the surface, or to the view's lower edge if that is lower.
  const auto lowest = [](const MeshData& mesh) {
    float y = 0.0f;
    for (const MeshVertex& vertex : mesh.vertices) y = std::min(y, vertex.position[1]);
    return y;
  };
  EXPECT_FLOAT_EQ(lowest(section), static_cast<float>(-1.5 * model.ocean.depth_m()));
  water.buildSection(model.ocean.depth_m(), -20.0, 80.0, -500.0, -100.0f, section);
  EXPECT_FLOAT_EQ(lowest(section), -500.0f);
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
