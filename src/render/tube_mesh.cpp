#include "render/tube_mesh.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace buoysim {

namespace {

Eigen::Vector3f anyPerpendicular(const Eigen::Vector3f& direction) {
  const Eigen::Vector3f helper = std::abs(direction.z()) < 0.9f ? Eigen::Vector3f::UnitZ() : Eigen::Vector3f::UnitX();
  return direction.cross(helper).cross(direction).normalized();
}

}  // namespace

void appendTube(std::span<const Eigen::Vector3f> centres_m, std::span<const Eigen::Vector4f> colours, float radius_m,
                int sides, MeshData& mesh) {
  const std::size_t nodes = centres_m.size();
  if (nodes < 2 || colours.size() != nodes || sides < 3) return;
  const std::uint32_t first = mesh.nextIndex();
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();
  for (std::size_t i = 0; i < nodes; ++i) {
    // Tangent from the neighbours (one-sided at the ends) bisects the bend at a node.
    const Eigen::Vector3f& before = centres_m[i > 0 ? i - 1 : i];
    const Eigen::Vector3f& after = centres_m[i + 1 < nodes ? i + 1 : i];
    Eigen::Vector3f tangent = after - before;
    tangent = tangent.squaredNorm() > 1e-12f ? tangent.normalized() : Eigen::Vector3f::UnitY();
    // Parallel transport: keep the previous ring's reference direction, made perpendicular.
    normal = i == 0 ? anyPerpendicular(tangent) : (normal - normal.dot(tangent) * tangent);
    normal = normal.squaredNorm() > 1e-12f ? normal.normalized() : anyPerpendicular(tangent);
    const Eigen::Vector3f binormal = tangent.cross(normal);
    for (int side = 0; side < sides; ++side) {
      const float angle = 2.0f * std::numbers::pi_v<float> * static_cast<float>(side) / static_cast<float>(sides);
      const Eigen::Vector3f radial = std::cos(angle) * normal + std::sin(angle) * binormal;
      mesh.addVertex(centres_m[i] + radius_m * radial, radial, colours[i]);
    }
  }
  const auto ring = static_cast<std::uint32_t>(sides);
  for (std::uint32_t i = 0; i + 1 < nodes; ++i) {
    for (std::uint32_t side = 0; side < ring; ++side) {
      const std::uint32_t next = (side + 1) % ring;
      mesh.addQuad(first + i * ring + side, first + i * ring + next, first + (i + 1) * ring + next,
                   first + (i + 1) * ring + side);
    }
  }
}

}  // namespace buoysim
