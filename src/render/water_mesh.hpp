// The sea surface as a static grid in the world's horizontal plane (x = X, z = Y): square
// cells of an eighth of the dominant wavelength over the SurfacePatch, growing beyond it
// out to the horizon (its last ring lies beyond the camera's far plane: draw it with
// GL_DEPTH_CLAMP). Moderate cells rather than long slivers keep llvmpipe fast
// (PLATFORM.md). The water shaders lift each vertex to the patch's elevation and take the
// per-fragment normal from its slopes, so the grid is built once, whatever the sea does.
// It is the plan view's sea, seen from straight above at one scale; the perspective views
// draw water_rings.hpp's, fine near their eye. The side view's section and water line follow
// the drawn surface along their cut, Y = 0.
#pragma once

#include <cstdint>
#include <vector>

#include "render/mesh_data.hpp"
#include "render/surface_patch.hpp"

namespace buoysim {

// A vertex of a water mesh: its place on the mean surface (world x, z, relative to the
// mesh's origin) and the size of its cells there, which sets how finely the shader lifts it
// (the relief a cell can carry: water.vert).
struct WaterVertex {
  float x_m, z_m, cell_m;
};
struct WaterGrid {
  std::vector<WaterVertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from above
};

class WaterMesh {
 public:
  WaterMesh(const SurfacePatch& patch, double dominantWavelength_m);

  // The flat grid (its origin the world's) into `grid`.
  void build(WaterGrid& grid) const;
  // The side view's cut through the sea at z = behind_m: from the drawn surface (the patch's
  // last advance) down below the seabed (the section shader colours water and sand), over
  // [xMin, xMax], and at least down to yMin_m (the view's lower edge: a wide, shallow scene
  // sees far below its bed).
  void buildSection(double depth_m, double xMin_m, double xMax_m, double yMin_m, float behind_m, MeshData& mesh) const;
  // The side view's water line: a ribbon thickness_m tall centred on the drawn surface, at
  // z = front_m. Drawn anti-aliased over the single-sampled section, it is the crisp
  // boundary between sea and sky.
  void appendSurfaceLine(double xMin_m, double xMax_m, float thickness_m, float front_m, const Eigen::Vector4f& colour,
                         MeshData& mesh) const;

  int columnCount() const { return static_cast<int>(columnX_m_.size()); }
  int rowCount() const { return static_cast<int>(rowZ_m_.size()); }

 private:
  const SurfacePatch& patch_;
  std::vector<double> columnX_m_;
  std::vector<double> rowZ_m_;
};

// Coordinates spaced `spacing_m` over [nearMin_m, nearMax_m], growing by `growth` per step
// beyond it out to +-reach_m (shared by the water's columns and rows).
std::vector<double> gradedCoordinates(double nearMin_m, double nearMax_m, double spacing_m, double growth,
                                      double reach_m);

}  // namespace buoysim
