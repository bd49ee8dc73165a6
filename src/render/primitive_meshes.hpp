// Closed solids appended to a mesh in world coordinates: the buoy's hull and mast, the
// light, the clump and the anchor block.
#pragma once

#include <Eigen/Core>

#include "render/mesh_data.hpp"

namespace buoysim {

// A vertical cylinder with flat caps, from base (centre of the bottom) up by height_m, its
// side cut into `rows` bands (the shaders decide what hides the buoy's hull per vertex).
void appendCylinder(const Eigen::Vector3f& base_m, float radius_m, float height_m, int sides,
                    const Eigen::Vector4f& colour, MeshData& mesh, int rows = 1);
void appendSphere(const Eigen::Vector3f& centre_m, float radius_m, int segments, const Eigen::Vector4f& colour,
                  MeshData& mesh);
// An axis-aligned box.
void appendBox(const Eigen::Vector3f& centre_m, const Eigen::Vector3f& halfSize_m, const Eigen::Vector4f& colour,
               MeshData& mesh);

}  // namespace buoysim
