// The perspective views' sea mesh: it covers every point of the sea the picture shows, at
// every elevation from 2 to 90 degrees; its cells are fine near the eye (half a texel of
// the patch: the crests' relief) and grow with the distance; no edge runs straight out from
// the eye (crest outlines would step along such edges) and the mesh stays moderate.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "render/camera.hpp"
#include "render/water_rings.hpp"

namespace buoysim {
namespace {

constexpr double kPatchSpacing_m = 3.0, kAmplitude_m = 3.0, kPixel_rad = 0.0025;

CameraView viewAt(double elevation_deg, double distance_m) {
  CameraSettings camera;
  camera.preset = ViewPreset::Follow;
  camera.elevation_deg = elevation_deg;
  camera.distance_m = distance_m;
  camera.azimuth_deg = -60.0;
  camera.fov_deg = 40.0;
  const SystemBounds bounds = boundsOf({{0.0f, -60.0f, 0.0f}, {50.0f, 4.0f, 10.0f}});
  return CameraRig(camera, bounds, 1280, 720, 4.0).viewAt({46.0f, 1.5f, 0.0f});
}

// Whether the ground point (x, z) relative to the eye lies in one of the grid's triangles.
bool covered(const WaterGrid& grid, const Eigen::Vector2d& point) {
  for (std::size_t t = 0; t + 2 < grid.indices.size(); t += 3) {
    Eigen::Vector2d corner[3];
    for (int c = 0; c < 3; ++c) {
      const WaterVertex& v = grid.vertices[grid.indices[t + static_cast<std::size_t>(c)]];
      corner[c] = {v.x_m, v.z_m};
    }
    const auto side = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
      return (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
    };
    const double s0 = side(corner[0], corner[1], point), s1 = side(corner[1], corner[2], point),
                 s2 = side(corner[2], corner[0], point);
    if ((s0 >= -1e-9 && s1 >= -1e-9 && s2 >= -1e-9) || (s0 <= 1e-9 && s1 <= 1e-9 && s2 <= 1e-9)) return true;
  }
  return false;
}

TEST(WaterRings, CoverTheSeaThePictureShowsAtEveryElevation) {
  for (const double elevation_deg : {2.0, 5.0, 10.0, 30.0, 60.0, 90.0}) {
    const CameraView view = viewAt(elevation_deg, 40.0);
    const WaterRings rings(view, kPatchSpacing_m, 900.0, kAmplitude_m, kAmplitude_m, kPixel_rad, 300.0);
    WaterGrid grid;
    rings.build(grid);
    ASSERT_FALSE(grid.indices.empty());
    EXPECT_LT(grid.vertices.size(), 12000u) << "at " << elevation_deg << " degrees";
    // Rays through the picture that meet the mean level (and the troughs below it) within
    // the mesh's reach.
    int rays = 0;
    for (float ndcY = -1.0f; ndcY <= 1.0f; ndcY += 0.125f) {
      for (float ndcX = -1.0f; ndcX <= 1.0f; ndcX += 0.125f) {
        const Eigen::Vector3f d =
            (view.forward + view.right * (ndcX * view.tanHalfFovY * view.aspect) + view.up * (ndcY * view.tanHalfFovY))
                .normalized();
        if (d.y() > -1e-3f) continue;
        for (const double level_m : {0.0, -kAmplitude_m}) {
          const double along_m = (view.eye_m.y() - level_m) / -d.y();
          if (along_m * std::hypot(d.x(), d.z()) > 20000.0) continue;
          const Eigen::Vector2d ground(along_m * d.x(), along_m * d.z());
          EXPECT_TRUE(covered(grid, ground)) << "at " << elevation_deg << " degrees, NDC " << ndcX << ", " << ndcY
                                             << ", level " << level_m;
          ++rays;
        }
      }
    }
    EXPECT_GT(rays, 40) << "at " << elevation_deg << " degrees";
  }
}

TEST(WaterRings, CellsAreFineNearTheEyeAndGrowAwayFromIt) {
  const CameraView view = viewAt(4.0, 40.0);
  const WaterRings rings(view, kPatchSpacing_m, 900.0, kAmplitude_m, kAmplitude_m, kPixel_rad, 300.0);
  WaterGrid grid;
  rings.build(grid);
  // The rings' radii and the steps between them.
  std::vector<double> radii;
  for (const WaterVertex& v : grid.vertices) radii.push_back(std::round(1e3 * std::hypot(v.x_m, v.z_m)) / 1e3);
  std::sort(radii.begin(), radii.end());
  radii.erase(std::unique(radii.begin(), radii.end()), radii.end());
  double nearStep_m = 0.0, farStep_m = 0.0;
  for (std::size_t k = 0; k + 1 < radii.size(); ++k) {
    if (radii[k] < 30.0) nearStep_m = std::max(nearStep_m, radii[k + 1] - radii[k]);
    if (radii[k] > 400.0 && radii[k] < 900.0) farStep_m = std::max(farStep_m, radii[k + 1] - radii[k]);
  }
  EXPECT_LE(nearStep_m, 0.5 * kPatchSpacing_m + 1e-3) << "the crests are resolved near the eye";
  EXPECT_GT(farStep_m, 4.0 * kPatchSpacing_m);
  for (const WaterVertex& v : grid.vertices) {
    if (std::hypot(v.x_m, v.z_m) < 30.0) {
      EXPECT_LE(v.cell_m, 0.5 * kPatchSpacing_m + 1e-3);
    }
  }
  EXPECT_TRUE(rings.layout().horizonVisible);
  // Every other ring turned: no edge lies along a ray from the eye's ground point (beyond
  // the first rings), but along the wedge's two sides.
  const double first = rings.layout().firstAzimuth_rad, last = rings.layout().lastAzimuth_rad;
  int radialEdges = 0;
  for (std::size_t t = 0; t + 2 < grid.indices.size(); t += 3) {
    for (int c = 0; c < 3; ++c) {
      const WaterVertex& a = grid.vertices[grid.indices[t + static_cast<std::size_t>(c)]];
      const WaterVertex& b = grid.vertices[grid.indices[t + static_cast<std::size_t>((c + 1) % 3)]];
      const double ra = std::hypot(a.x_m, a.z_m), rb = std::hypot(b.x_m, b.z_m);
      if (std::min(ra, rb) < 50.0 || std::abs(ra - rb) < 1e-3) continue;
      const double cross = a.x_m * b.z_m - a.z_m * b.x_m;
      const double azimuth = std::atan2(a.z_m, a.x_m);
      const bool side = std::abs(std::remainder(azimuth - first, 2.0 * std::numbers::pi)) < 1e-4 ||
                        std::abs(std::remainder(azimuth - last, 2.0 * std::numbers::pi)) < 1e-4;
      if (!side && std::abs(cross) < 1e-6 * ra * rb) ++radialEdges;
    }
  }
  EXPECT_EQ(radialEdges, 0);
}

}  // namespace
}  // namespace buoysim
