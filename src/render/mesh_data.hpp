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

// Consecutive vertices that hold whole triangles of a compact part of a mesh (the hull, a
// stretch of the rope): the renderer draws anti-aliased only the screen boxes of pieces.
struct MeshPiece {
  std::uint32_t first = 0;
  std::uint32_t count = 0;
};

struct MeshData {
  std::vector<MeshVertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles
  std::vector<MeshPiece> pieces;       // empty: the mesh is one piece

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
  // Closes the piece of the vertices added since `first`.
  void addPiece(std::uint32_t first) { pieces.push_back({first, nextIndex() - first}); }
  void clear() {
    vertices.clear();
    indices.clear();
    pieces.clear();
  }
};

}  // namespace buoysim
