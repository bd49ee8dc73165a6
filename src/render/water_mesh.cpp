#include "render/water_mesh.hpp"

#include <algorithm>
#include <cmath>

namespace buoysim {

namespace {

constexpr double kHorizonReach_m = 30000.0;
constexpr double kColumnsPerWavelength = 24.0;
constexpr double kFarGrowth = 1.35;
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

WaterMesh::WaterMesh(const Ocean& ocean, const SystemBounds& bounds) : ocean_(ocean) {
  const double width_m = bounds.xMax_m - bounds.xMin_m;
  const double margin_m = std::max(width_m, ocean.depth_m());
  const double xNear0 = bounds.xMin_m - margin_m, xNear1 = bounds.xMax_m + margin_m;
  const double wavelength_m = ocean.hasWaves() ? ocean.wavelength_m() : 1e9;
  const double dx_m = std::clamp(wavelength_m / kColumnsPerWavelength, 0.5, (xNear1 - xNear0) / 48.0);
  columnX_m_ = gradedCoordinates(xNear0, xNear1, dx_m, kFarGrowth, kHorizonReach_m);
  // A column resolves the wave while the spacing stays below ~1/8 of a wavelength.
  columnWaveWeight_.resize(columnX_m_.size());
  for (std::size_t i = 0; i < columnX_m_.size(); ++i) {
    const double left = columnX_m_[i > 0 ? i - 1 : i], right = columnX_m_[i + 1 < columnX_m_.size() ? i + 1 : i];
    const double spacing = 0.5 * (right - left);
    columnWaveWeight_[i] = std::clamp((wavelength_m / 8.0 - spacing) / (wavelength_m / 8.0 - wavelength_m / 24.0), 0.0, 1.0);
  }
  // Rows across: cells a few columns wide near the system (the field does not vary along z).
  const double zNear_m = 0.5 * (xNear1 - xNear0);
  rowZ_m_ = gradedCoordinates(-zNear_m, zNear_m, 4.0 * dx_m, kFarGrowth, kHorizonReach_m);
  sampledXMin_m_ = xNear0;
  sampledXMax_m_ = xNear1;
}

Eigen::Vector2d WaterMesh::surfacePoint(double x0_m, double t_s, double waveWeight) const {
  const Vec3 displacement = ocean_.displacement_m(Vec3(x0_m, 0.0, 0.0), t_s);  // zeta is positive down
  return {x0_m + waveWeight * displacement.x(), -waveWeight * displacement.z()};
}

void WaterMesh::buildSection(double t_s, double xMin_m, double xMax_m, float behind_m, MeshData& mesh) const {
  // Moderate cells, not a strip of slivers (PLATFORM.md): 64 columns by 8 rows.
  constexpr int kColumns = 64, kRows = 8;
  mesh.clear();
  const double bottom_m = -1.5 * ocean_.depth_m();
  const Eigen::Vector3f towardsViewer = Eigen::Vector3f::UnitZ();
  for (int i = 0; i <= kColumns; ++i) {
    const double x0 = xMin_m + (xMax_m - xMin_m) * i / kColumns;
    const Eigen::Vector2d top = surfacePoint(x0, t_s, 1.0);
    for (int j = 0; j <= kRows; ++j) {
      const double y = top.y() + (bottom_m - top.y()) * j / kRows;
      mesh.addVertex({static_cast<float>(top.x()), static_cast<float>(y), behind_m}, towardsViewer, kWaterTint);
    }
  }
  for (std::uint32_t i = 0; i < kColumns; ++i) {
    for (std::uint32_t j = 0; j < kRows; ++j) {
      const std::uint32_t a = i * (kRows + 1) + j;
      mesh.addQuad(a, a + 1, a + kRows + 2, a + kRows + 1);
    }
  }
}

void WaterMesh::appendSurfaceLine(double t_s, double xMin_m, double xMax_m, float thickness_m, float front_m,
                                  const Eigen::Vector4f& colour, MeshData& mesh) const {
  constexpr int kSegments = 160;
  const std::uint32_t first = mesh.nextIndex();
  const Eigen::Vector3f towardsViewer = Eigen::Vector3f::UnitZ();
  for (int i = 0; i <= kSegments; ++i) {
    const Eigen::Vector2d p = surfacePoint(xMin_m + (xMax_m - xMin_m) * i / kSegments, t_s, 1.0);
    const auto x = static_cast<float>(p.x()), y = static_cast<float>(p.y());
    mesh.addVertex({x, y - 0.5f * thickness_m, front_m}, towardsViewer, colour);
    mesh.addVertex({x, y + 0.5f * thickness_m, front_m}, towardsViewer, colour);
  }
  for (std::uint32_t i = 0; i < kSegments; ++i) mesh.addQuad(first + 2 * i, first + 2 * i + 2, first + 2 * i + 3, first + 2 * i + 1);
}

void WaterMesh::build(double t_s, MeshData& mesh) const {
  mesh.clear();
  const std::size_t columns = columnX_m_.size(), rows = rowZ_m_.size();
  mesh.vertices.reserve(columns * rows);
  constexpr double kSlopeStep_m = 0.25;
  std::vector<Eigen::Vector3f> surfaceAt(columns), normalAt(columns);
  for (std::size_t i = 0; i < columns; ++i) {
    const double x0 = columnX_m_[i], weight = columnWaveWeight_[i];
    const Eigen::Vector2d here = surfacePoint(x0, t_s, weight);
    const Eigen::Vector2d tangent =
        surfacePoint(x0 + kSlopeStep_m, t_s, weight) - surfacePoint(x0 - kSlopeStep_m, t_s, weight);
    surfaceAt[i] = {static_cast<float>(here.x()), static_cast<float>(here.y()), 0.0f};
    normalAt[i] = Eigen::Vector3f(static_cast<float>(-tangent.y()), static_cast<float>(tangent.x()), 0.0f).normalized();
  }
  for (std::size_t j = 0; j < rows; ++j) {
    const auto z = static_cast<float>(rowZ_m_[j]);
    for (std::size_t i = 0; i < columns; ++i) {
      mesh.addVertex({surfaceAt[i].x(), surfaceAt[i].y(), z}, normalAt[i], kWaterTint);
    }
  }
  const auto index = [columns](std::size_t i, std::size_t j) { return static_cast<std::uint32_t>(j * columns + i); };
  for (std::size_t j = 0; j + 1 < rows; ++j) {
    for (std::size_t i = 0; i + 1 < columns; ++i) {
      mesh.addQuad(index(i, j), index(i, j + 1), index(i + 1, j + 1), index(i + 1, j));
    }
  }
}

void WaterMesh::sampleElevation(double t_s, std::vector<float>& elevation_m) const {
  elevation_m.resize(kElevationSamples);
  for (int i = 0; i < kElevationSamples; ++i) {
    const double x = sampledXMin_m_ + (sampledXMax_m_ - sampledXMin_m_) * i / (kElevationSamples - 1);
    elevation_m[static_cast<std::size_t>(i)] = static_cast<float>(ocean_.elevation_m(x, 0.0, t_s));
  }
}

}  // namespace buoysim
