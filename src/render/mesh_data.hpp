// CPU-side triangle meshes in the renderer's world frame (x = X north, y UP = -Z_down,
// z = Y east; right-handed).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace buoysim {

struct MeshVertex {
  float position[3];
  float normal[3];
  float colour[4];  // linear RGB and alpha
};

struct MeshData {
  std::vector<MeshVertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles

  void addVertex(const Eigen::Vector3f& position, const Eigen::Vector3f& normal, const Eigen::Vector4f& colour) {
    vertices.push_back({{position.x(), position.y(), position.z()},
                        {normal.x(), normal.y(), normal.z()},
                        {colour.x(), colour.y(), colour.z(), colour.w()}});
  }
  void addTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) { indices.insert(indices.end(), {a, b, c}); }
  // Two triangles a-b-c, a-c-d of a quad given counter-clockwise.
  void addQuad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    addTriangle(a, b, c);
    addTriangle(a, c, d);
  }
  std::uint32_t nextIndex() const { return static_cast<std::uint32_t>(vertices.size()); }
  void clear() {
    vertices.clear();
    indices.clear();
  }
};

}  // namespace buoysim
