#include "render/gpu_mesh.hpp"

#include <cstddef>

namespace buoysim {

GpuMesh::GpuMesh(std::size_t vertexBytes, std::vector<VertexAttribute> attributes) : vertexBytes_(vertexBytes) {
  glGenVertexArrays(1, &vertexArray_);
  glGenBuffers(1, &vertexBuffer_);
  glGenBuffers(1, &indexBuffer_);
  glBindVertexArray(vertexArray_);
  glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);
  for (std::size_t location = 0; location < attributes.size(); ++location) {
    const auto index = static_cast<GLuint>(location);
    glEnableVertexAttribArray(index);
    glVertexAttribPointer(index, attributes[location].components, GL_FLOAT, GL_FALSE, static_cast<GLsizei>(vertexBytes),
                          reinterpret_cast<const void*>(attributes[location].offset));
  }
  glBindVertexArray(0);
}

GpuMesh GpuMesh::forMeshVertices() {
  return GpuMesh(sizeof(MeshVertex), {{3, offsetof(MeshVertex, position)},
                                      {3, offsetof(MeshVertex, normal)},
                                      {4, offsetof(MeshVertex, colour)}});
}

GpuMesh::GpuMesh(GpuMesh&& other) noexcept
    : vertexBytes_(other.vertexBytes_),
      vertexArray_(other.vertexArray_),
      vertexBuffer_(other.vertexBuffer_),
      indexBuffer_(other.indexBuffer_),
      indexCount_(other.indexCount_) {
  other.vertexArray_ = other.vertexBuffer_ = other.indexBuffer_ = 0;
}

GpuMesh::~GpuMesh() {
  if (vertexArray_ == 0) return;
  glDeleteBuffers(1, &vertexBuffer_);
  glDeleteBuffers(1, &indexBuffer_);
  glDeleteVertexArrays(1, &vertexArray_);
}

void GpuMesh::upload(const void* vertices, std::size_t vertexCount, std::span<const std::uint32_t> indices) {
  glBindVertexArray(vertexArray_);
  glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertexCount * vertexBytes_), vertices, GL_DYNAMIC_DRAW);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size_bytes()), indices.data(), GL_DYNAMIC_DRAW);
  indexCount_ = static_cast<GLsizei>(indices.size());
  glBindVertexArray(0);
}

void GpuMesh::draw() const {
  if (indexCount_ == 0) return;
  glBindVertexArray(vertexArray_);
  glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

}  // namespace buoysim
