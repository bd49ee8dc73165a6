// A vertex array with its vertex and index buffers, re-uploadable every frame (the rope,
// the water and the overlay change each frame; the buoy's shape does not).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "render/gl.hpp"
#include "render/mesh_data.hpp"

namespace buoysim {

struct VertexAttribute {
  int components;      // floats
  std::size_t offset;  // bytes into the vertex
};

class GpuMesh {
 public:
  GpuMesh(std::size_t vertexBytes, std::vector<VertexAttribute> attributes);
  // The layout of MeshVertex: position, normal, colour at locations 0, 1, 2.
  static GpuMesh forMeshVertices();
  ~GpuMesh();
  GpuMesh(GpuMesh&& other) noexcept;
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;
  GpuMesh& operator=(GpuMesh&&) = delete;

  void upload(const void* vertices, std::size_t vertexCount, std::span<const std::uint32_t> indices);
  void upload(const MeshData& mesh) { upload(mesh.vertices.data(), mesh.vertices.size(), mesh.indices); }
  void draw() const;

 private:
  std::size_t vertexBytes_;
  GLuint vertexArray_ = 0;
  GLuint vertexBuffer_ = 0;
  GLuint indexBuffer_ = 0;
  GLsizei indexCount_ = 0;
};

}  // namespace buoysim
