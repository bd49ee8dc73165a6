#include "render/primitive_meshes.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <numbers>

namespace buoysim {

namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

// The direction at `side` of `sides` around a circle spanned by u and v.
Eigen::Vector3f around(const Eigen::Vector3f& u, const Eigen::Vector3f& v, int side, int sides) {
  const float angle = kTwoPi * static_cast<float>(side) / static_cast<float>(sides);
  return std::cos(angle) * u + std::sin(angle) * v;
}

// Triangles a-b-c counter-clockwise seen from the side `normal` points to, for a fan or strip
// laid out anticlockwise from u towards v.
bool facesAlongUxV(const Eigen::Vector3f& u, const Eigen::Vector3f& v, const Eigen::Vector3f& normal) {
  return u.cross(v).dot(normal) > 0.0f;
}

const Eigen::Vector3f kHorizontalU = Eigen::Vector3f::UnitX(), kHorizontalV = Eigen::Vector3f::UnitZ();

}  // namespace

void appendDisc(const Eigen::Vector3f& centre_m, const Eigen::Vector3f& u, const Eigen::Vector3f& v, float radius_m,
                int sides, const Eigen::Vector3f& normal, const Eigen::Vector4f& colour, MeshData& mesh) {
  const std::uint32_t middle = mesh.nextIndex();
  mesh.addVertex(centre_m, normal, colour);
  for (int side = 0; side <= sides; ++side)
    mesh.addVertex(centre_m + radius_m * around(u, v, side, sides), normal, colour);
  const bool alongUxV = facesAlongUxV(u, v, normal);
  for (std::uint32_t side = 0; side < static_cast<std::uint32_t>(sides); ++side) {
    if (alongUxV) {
      mesh.addTriangle(middle, middle + 1 + side, middle + 2 + side);
    } else {
      mesh.addTriangle(middle, middle + 2 + side, middle + 1 + side);
    }
  }
}

void appendCylinderWall(const Eigen::Vector3f& base_m, const Eigen::Vector3f& along, const Eigen::Vector3f& u,
                        const Eigen::Vector3f& v, float radius_m, float length_m, int sides, int segments,
                        const Eigen::Vector4f& colour, MeshData& mesh) {
  const std::uint32_t first = mesh.nextIndex();
  for (int side = 0; side <= sides; ++side) {
    const Eigen::Vector3f radial = around(u, v, side, sides);
    for (int k = 0; k <= segments; ++k) {
      const float s_m = length_m * static_cast<float>(k) / static_cast<float>(segments);
      mesh.addVertex(base_m + radius_m * radial + s_m * along, radial, colour);
    }
  }
  const auto stride = static_cast<std::uint32_t>(segments + 1);
  for (std::uint32_t side = 0; side < static_cast<std::uint32_t>(sides); ++side) {
    for (std::uint32_t k = 0; k < static_cast<std::uint32_t>(segments); ++k) {
      const std::uint32_t a = first + side * stride + k;
      mesh.addQuad(a, a + 1, a + stride + 1, a + stride);
    }
  }
}

void appendCylinder(const Eigen::Vector3f& base_m, float radius_m, float height_m, int sides,
                    const Eigen::Vector4f& colour, MeshData& mesh, int rows) {
  const Eigen::Vector3f up = Eigen::Vector3f::UnitY();
  appendCylinderWall(base_m, up, kHorizontalU, kHorizontalV, radius_m, height_m, sides, rows, colour, mesh);
  appendDisc(base_m, kHorizontalU, kHorizontalV, radius_m, sides, -up, colour, mesh);
  appendDisc(base_m + Eigen::Vector3f(0.0f, height_m, 0.0f), kHorizontalU, kHorizontalV, radius_m, sides, up, colour,
             mesh);
}

void appendRing(const Eigen::Vector3f& centre_m, const Eigen::Vector3f& u, const Eigen::Vector3f& v,
                const Eigen::Vector2f& inner_m, const Eigen::Vector2f& outer_m, int sides, const Eigen::Vector3f& normal,
                const Eigen::Vector4f& colour, MeshData& mesh) {
  const std::uint32_t first = mesh.nextIndex();
  for (int side = 0; side <= sides; ++side) {
    const float angle = kTwoPi * static_cast<float>(side) / static_cast<float>(sides);
    const float c = std::cos(angle), s = std::sin(angle);
    mesh.addVertex(centre_m + (inner_m.x() * c) * u + (inner_m.y() * s) * v, normal, colour);
    mesh.addVertex(centre_m + (outer_m.x() * c) * u + (outer_m.y() * s) * v, normal, colour);
  }
  const bool alongUxV = facesAlongUxV(u, v, normal);
  for (std::uint32_t side = 0; side < static_cast<std::uint32_t>(sides); ++side) {
    const std::uint32_t inner = first + 2 * side;
    if (alongUxV) {
      mesh.addQuad(inner, inner + 1, inner + 3, inner + 2);
    } else {
      mesh.addQuad(inner, inner + 2, inner + 3, inner + 1);
    }
  }
}

void appendRing(const Eigen::Vector3f& centre_m, float innerRadius_m, float outerRadius_m, int sides,
                const Eigen::Vector4f& colour, MeshData& mesh) {
  appendRing(centre_m, kHorizontalU, kHorizontalV, {innerRadius_m, innerRadius_m}, {outerRadius_m, outerRadius_m}, sides,
             Eigen::Vector3f::UnitY(), colour, mesh);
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

void appendBox(const Eigen::Vector3f& centre_m, const Eigen::Matrix3f& axes, const Eigen::Vector3f& halfSize_m,
               const Eigen::Vector4f& colour, MeshData& mesh) {
  for (int axis = 0; axis < 3; ++axis) {
    for (const float sign : {-1.0f, 1.0f}) {
      const Eigen::Vector3f normal = sign * axes.col(axis);
      const Eigen::Vector3f u = axes.col((axis + 1) % 3) * halfSize_m[(axis + 1) % 3];
      const Eigen::Vector3f v = axes.col((axis + 2) % 3) * halfSize_m[(axis + 2) % 3];
      const Eigen::Vector3f faceCentre = centre_m + halfSize_m[axis] * normal;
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

void appendBox(const Eigen::Vector3f& centre_m, const Eigen::Vector3f& halfSize_m, const Eigen::Vector4f& colour,
               MeshData& mesh) {
  appendBox(centre_m, Eigen::Matrix3f::Identity(), halfSize_m, colour, mesh);
}

}  // namespace buoysim
