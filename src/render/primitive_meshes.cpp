#include "render/primitive_meshes.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace buoysim {

namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

void appendDisc(const Eigen::Vector3f& centre, float radius, int sides, const Eigen::Vector3f& normal,
                const Eigen::Vector4f& colour, MeshData& mesh) {
  const std::uint32_t middle = mesh.nextIndex();
  mesh.addVertex(centre, normal, colour);
  for (int side = 0; side <= sides; ++side) {
    const float angle = kTwoPi * static_cast<float>(side) / static_cast<float>(sides);
    mesh.addVertex(centre + radius * Eigen::Vector3f(std::cos(angle), 0.0f, std::sin(angle)), normal, colour);
  }
  for (std::uint32_t side = 0; side < static_cast<std::uint32_t>(sides); ++side) {
    // Counter-clockwise seen from the side the normal points to.
    if (normal.y() > 0.0f) {
      mesh.addTriangle(middle, middle + 2 + side, middle + 1 + side);
    } else {
      mesh.addTriangle(middle, middle + 1 + side, middle + 2 + side);
    }
  }
}

}  // namespace

void appendCylinder(const Eigen::Vector3f& base_m, float radius_m, float height_m, int sides,
                    const Eigen::Vector4f& colour, MeshData& mesh, int rows) {
  const std::uint32_t first = mesh.nextIndex(), column = static_cast<std::uint32_t>(rows) + 1;
  for (int side = 0; side <= sides; ++side) {
    const float angle = kTwoPi * static_cast<float>(side) / static_cast<float>(sides);
    const Eigen::Vector3f radial(std::cos(angle), 0.0f, std::sin(angle));
    for (int row = 0; row <= rows; ++row) {
      const float up_m = height_m * static_cast<float>(row) / static_cast<float>(rows);
      mesh.addVertex(base_m + radius_m * radial + Eigen::Vector3f(0.0f, up_m, 0.0f), radial, colour);
    }
  }
  for (std::uint32_t side = 0; side < static_cast<std::uint32_t>(sides); ++side) {
    for (std::uint32_t row = 0; row < column - 1; ++row) {
      const std::uint32_t bottom = first + column * side + row;
      mesh.addQuad(bottom, bottom + 1, bottom + column + 1, bottom + column);
    }
  }
  appendDisc(base_m, radius_m, sides, -Eigen::Vector3f::UnitY(), colour, mesh);
  appendDisc(base_m + Eigen::Vector3f(0.0f, height_m, 0.0f), radius_m, sides, Eigen::Vector3f::UnitY(), colour, mesh);
}

void appendSphere(const Eigen::Vector3f& centre_m, float radius_m, int segments, const Eigen::Vector4f& colour,
                  MeshData& mesh) {
  const std::uint32_t first = mesh.nextIndex();
  const int rings = segments / 2;
  for (int ring = 0; ring <= rings; ++ring) {
    const float polar = std::numbers::pi_v<float> * static_cast<float>(ring) / static_cast<float>(rings);
    for (int side = 0; side <= segments; ++side) {
      const float azimuth = kTwoPi * static_cast<float>(side) / static_cast<float>(segments);
      const Eigen::Vector3f radial(std::sin(polar) * std::cos(azimuth), std::cos(polar),
                                   std::sin(polar) * std::sin(azimuth));
      mesh.addVertex(centre_m + radius_m * radial, radial, colour);
    }
  }
  const auto stride = static_cast<std::uint32_t>(segments + 1);
  for (std::uint32_t ring = 0; ring < static_cast<std::uint32_t>(rings); ++ring) {
    for (std::uint32_t side = 0; side < static_cast<std::uint32_t>(segments); ++side) {
      const std::uint32_t a = first + ring * stride + side;
      mesh.addQuad(a, a + 1, a + stride + 1, a + stride);
    }
  }
}

void appendBox(const Eigen::Vector3f& centre_m, const Eigen::Vector3f& halfSize_m, const Eigen::Vector4f& colour,
               MeshData& mesh) {
  for (int axis = 0; axis < 3; ++axis) {
    for (const float sign : {-1.0f, 1.0f}) {
      Eigen::Vector3f normal = Eigen::Vector3f::Zero();
      normal[axis] = sign;
      const Eigen::Vector3f u = Eigen::Vector3f::Unit((axis + 1) % 3) * halfSize_m[(axis + 1) % 3];
      const Eigen::Vector3f v = Eigen::Vector3f::Unit((axis + 2) % 3) * halfSize_m[(axis + 2) % 3];
      const Eigen::Vector3f faceCentre = centre_m + normal.cwiseProduct(halfSize_m);
      const std::uint32_t first = mesh.nextIndex();
      for (const auto& [a, b] : std::array<std::array<float, 2>, 4>{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}}) {
        mesh.addVertex(faceCentre + a * u + b * v, normal, colour);
      }
      if (sign > 0.0f) {
        mesh.addQuad(first, first + 1, first + 2, first + 3);
      } else {
        mesh.addQuad(first, first + 3, first + 2, first + 1);
      }
    }
  }
}

}  // namespace buoysim
