#include "render/lantern_halo.hpp"

#include <array>

namespace buoysim {

void appendHalo(const Eigen::Vector3f& centre_m, float radius_m, const CameraView& view, const Eigen::Vector4f& colour,
                MeshData& mesh) {
  const Eigen::Vector3f facing = -view.forward;
  const std::uint32_t first = mesh.nextIndex();
  for (const auto& [a, b] : std::array<std::array<float, 2>, 4>{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}})
    mesh.addVertex(centre_m + radius_m * (a * view.right + b * view.up), facing, colour);
  mesh.addQuad(first, first + 1, first + 2, first + 3);
}

}  // namespace buoysim
