// The sea surface as a grid displaced by the Ocean's own Airy field (the one the physics
// uses): each column x0 moves to (x0 + xi, eta). The field is uniform across the waves, so
// one evaluation per column serves every row. Columns are dense (a fixed fraction of a
// wavelength) over the system and grow geometrically towards the horizon, rows likewise:
// moderate cells instead of long slivers keep llvmpipe fast (PLATFORM.md), and the far,
// coarse columns fade to a flat sea so waves never alias there.
#pragma once

#include <vector>

#include "core/ocean.hpp"
#include "render/camera.hpp"
#include "render/mesh_data.hpp"

namespace buoysim {

class WaterMesh {
 public:
  WaterMesh(const Ocean& ocean, const SystemBounds& bounds);

  // The surface at time t into `mesh` (same topology every call).
  void build(double t_s, MeshData& mesh) const;
  // The side view's cut through the sea at z = behind_m: from the displaced surface down
  // below the seabed (the section shader colours water and sand), over [xMin, xMax].
  void buildSection(double t_s, double xMin_m, double xMax_m, float behind_m, MeshData& mesh) const;
  // The side view's water line: a ribbon thickness_m tall centred on the displaced surface,
  // at z = front_m. Drawn anti-aliased over the single-sampled section, it is the crisp
  // boundary between sea and sky.
  void appendSurfaceLine(double t_s, double xMin_m, double xMax_m, float thickness_m, float front_m,
                         const Eigen::Vector4f& colour, MeshData& mesh) const;
  // The Eulerian elevation eta(x, t) at `elevationSampleCount` points over
  // [sampledRange first, second]: the waterline every object shader tests against.
  void sampleElevation(double t_s, std::vector<float>& elevation_m) const;
  double sampledXMin_m() const { return sampledXMin_m_; }
  double sampledXMax_m() const { return sampledXMax_m_; }
  static constexpr int kElevationSamples = 1024;

  int columnCount() const { return static_cast<int>(columnX_m_.size()); }
  int rowCount() const { return static_cast<int>(rowZ_m_.size()); }

 private:
  // The surface particle of mean position x0 at time t, in the world frame (x, y up).
  Eigen::Vector2d surfacePoint(double x0_m, double t_s, double waveWeight) const;

  const Ocean& ocean_;
  std::vector<double> columnX_m_;
  std::vector<double> columnWaveWeight_;  // 1 where the grid resolves the waves, 0 far out
  std::vector<double> rowZ_m_;
  double sampledXMin_m_ = 0.0;
  double sampledXMax_m_ = 0.0;
};

// Coordinates spaced `spacing_m` over [nearMin_m, nearMax_m], growing by `growth` per step
// beyond it out to +-reach_m (shared by the water's columns and rows).
std::vector<double> gradedCoordinates(double nearMin_m, double nearMax_m, double spacing_m, double growth,
                                      double reach_m);

}  // namespace buoysim
