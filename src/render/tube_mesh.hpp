// A smooth tube through a polyline (the rope), with a colour per node. Rings are oriented
// by parallel transport, so the tube never twists however the line bends.
#pragma once

#include <Eigen/Core>
#include <span>

#include "render/mesh_data.hpp"

namespace buoysim {

// Appends the tube to `mesh`; centres and colours have one entry per node (>= 2 nodes).
void appendTube(std::span<const Eigen::Vector3f> centres_m, std::span<const Eigen::Vector4f> colours, float radius_m,
                int sides, MeshData& mesh);

}  // namespace buoysim
