#include "render/water_mesh.hpp"

#include <algorithm>
#include <cmath>

namespace buoysim {

namespace {

constexpr double kHorizonReach_m = 30000.0;
constexpr double kFarGrowth = 1.5;  // the far sea is flat: its cells only need to stay moderate
// A last ring so far out that the sea's edge lies within a hundredth of a degree of the
// horizon (drawn with depth clamping, beyond the far plane): nearer, a sliver of sky shows
// under the horizon, its outline kinked where the grid's square corners reach further.
constexpr double kHorizonRing_m = 2.0e6;
const Eigen::Vector4f kWaterTint(1.0f, 1.0f, 1.0f, 1.0f);  // the water shader colours by optics

}  // namespace

std::vector<double> gradedCoordinates(double nearMin_m, double nearMax_m, double spacing_m, double growth,
                                      double reach_m) {
  const int nearCells = std::max(1, static_cast<int>(std::ceil((nearMax_m - nearMin_m) / spacing_m)));
  const double step_m = (nearMax_m - nearMin_m) / nearCells;
  std::vector<double> below;
  for (double x = nearMin_m, dx = step_m * growth; x > -reach_m; dx *= growth) {
    x -= dx;
    below.push_back(std::max(x, -reach_m));
  }
  std::vector<double> coordinates(below.rbegin(), below.rend());
  for (int i = 0; i <= nearCells; ++i) coordinates.push_back(nearMin_m + step_m * i);
  for (double x = nearMax_m, dx = step_m * growth; x < reach_m; dx *= growth) {
    x += dx;
    coordinates.push_back(std::min(x, reach_m));
  }
  return coordinates;
}

WaterMesh::WaterMesh(const SurfacePatch& patch, double dominantWavelength_m) : patch_(patch) {
  // The vertices carry only the gentle shape of the swell (its detail is per fragment), yet
  // a wavelength keeps 8 of them, so that outlines do not alias; no cell is under a texel.
  const double cell_m = std::max(patch.spacing_m(), dominantWavelength_m / 8.0);
  const double side_m = patch.spacing_m() * (patch.size() - 1);
  const Eigen::Vector2d low = patch.origin_m();
  for (auto* coordinates : {&columnX_m_, &rowZ_m_}) {
    const double start_m = coordinates == &columnX_m_ ? low.x() : low.y();
    *coordinates = gradedCoordinates(start_m, start_m + side_m, cell_m, kFarGrowth, kHorizonReach_m);
    coordinates->insert(coordinates->begin(), -kHorizonRing_m);
    coordinates->push_back(kHorizonRing_m);
  }
}

void WaterMesh::build(WaterGrid& grid) const {
  grid.vertices.clear();
  grid.indices.clear();
  const std::size_t columns = columnX_m_.size(), rows = rowZ_m_.size();
  grid.vertices.reserve(columns * rows);
  // A vertex's cell: the larger of its neighbours' spacings along either axis.
  const auto spacing = [](const std::vector<double>& coordinates, std::size_t k) {
    const double before = k > 0 ? coordinates[k] - coordinates[k - 1] : 0.0;
    const double after = k + 1 < coordinates.size() ? coordinates[k + 1] - coordinates[k] : 0.0;
    return std::max(before, after);
  };
  for (std::size_t j = 0; j < rows; ++j) {
    for (std::size_t i = 0; i < columns; ++i) {
      const double cell_m = std::max(spacing(columnX_m_, i), spacing(rowZ_m_, j));
      grid.vertices.push_back({static_cast<float>(columnX_m_[i]), static_cast<float>(rowZ_m_[j]), static_cast<float>(cell_m)});
    }
  }
  const auto index = [columns](std::size_t i, std::size_t j) { return static_cast<std::uint32_t>(j * columns + i); };
  for (std::size_t j = 0; j + 1 < rows; ++j) {
    for (std::size_t i = 0; i + 1 < columns; ++i) {
      grid.indices.insert(grid.indices.end(), {index(i, j), index(i, j + 1), index(i + 1, j + 1), index(i, j),
                                               index(i + 1, j + 1), index(i + 1, j)});
    }
  }
}

void WaterMesh::buildSection(double depth_m, double xMin_m, double xMax_m, double yMin_m, float behind_m,
                             MeshData& mesh) const {
  // Moderate cells, not a strip of slivers (PLATFORM.md): 64 columns by 8 rows.
  constexpr int kColumns = 64, kRows = 8;
  mesh.clear();
  const double bottom_m = std::min(-1.5 * depth_m, yMin_m);
  const Eigen::Vector3f towardsViewer = Eigen::Vector3f::UnitZ();
  for (int i = 0; i <= kColumns; ++i) {
    const double x = xMin_m + (xMax_m - xMin_m) * i / kColumns;
    const double top_m = patch_.drawnElevation_m(x, 0.0);
    for (int j = 0; j <= kRows; ++j) {
      const double y = top_m + (bottom_m - top_m) * j / kRows;
      mesh.addVertex({static_cast<float>(x), static_cast<float>(y), behind_m}, towardsViewer, kWaterTint);
    }
  }
  for (std::uint32_t i = 0; i < kColumns; ++i) {
    for (std::uint32_t j = 0; j < kRows; ++j) {
      const std::uint32_t a = i * (kRows + 1) + j;
      mesh.addQuad(a, a + 1, a + kRows + 2, a + kRows + 1);
    }
  }
}

void WaterMesh::appendSurfaceLine(double xMin_m, double xMax_m, float thickness_m, float front_m,
                                  const Eigen::Vector4f& colour, MeshData& mesh) const {
  constexpr int kSegments = 160;
  const std::uint32_t first = mesh.nextIndex();
  const Eigen::Vector3f towardsViewer = Eigen::Vector3f::UnitZ();
  for (int i = 0; i <= kSegments; ++i) {
    const double x_m = xMin_m + (xMax_m - xMin_m) * i / kSegments;
    const auto x = static_cast<float>(x_m), y = static_cast<float>(patch_.drawnElevation_m(x_m, 0.0));
    mesh.addVertex({x, y - 0.5f * thickness_m, front_m}, towardsViewer, colour);
    mesh.addVertex({x, y + 0.5f * thickness_m, front_m}, towardsViewer, colour);
  }
  for (std::uint32_t i = 0; i < kSegments; ++i) mesh.addQuad(first + 2 * i, first + 2 * i + 2, first + 2 * i + 3, first + 2 * i + 1);
}

}  // namespace buoysim
