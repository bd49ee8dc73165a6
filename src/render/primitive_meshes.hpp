// Closed solids and flat pieces appended to a mesh in world coordinates: the buoy's hull and
// mast, a spar's cylinders and the steps between them, the light, the clump and the anchor
// block, the foam at a waterline.
#pragma once

#include <Eigen/Core>

#include "render/mesh_data.hpp"

namespace buoysim {

// A vertical cylinder with flat caps, from base (centre of the bottom) up by height_m, its
// side cut into `rows` bands (the shaders decide what hides the buoy's hull per vertex).
void appendCylinder(const Eigen::Vector3f& base_m, float radius_m, float height_m, int sides,
                    const Eigen::Vector4f& colour, MeshData& mesh, int rows = 1);
// The wall of a cylinder about the unit axis `along`, from base_m (the axis point at its bottom)
// along it by length_m, in `segments` rings along its length (per-vertex shading under the
// water wants short ones); u and v are unit vectors across the axis with u x v = -along (as
// x, z, y are in the world).
void appendCylinderWall(const Eigen::Vector3f& base_m, const Eigen::Vector3f& along, const Eigen::Vector3f& u,
                        const Eigen::Vector3f& v, float radius_m, float length_m, int sides, int segments,
                        const Eigen::Vector4f& colour, MeshData& mesh);
// A flat disc in the plane of the unit vectors u and v, facing `normal` (+-u x v).
void appendDisc(const Eigen::Vector3f& centre_m, const Eigen::Vector3f& u, const Eigen::Vector3f& v, float radius_m,
                int sides, const Eigen::Vector3f& normal, const Eigen::Vector4f& colour, MeshData& mesh);
// A flat horizontal ring (annulus) centred on centre_m, facing up.
void appendRing(const Eigen::Vector3f& centre_m, float innerRadius_m, float outerRadius_m, int sides,
                const Eigen::Vector4f& colour, MeshData& mesh);
// A flat ring in the plane of the unit vectors u and v, facing `normal` (+-u x v), between two
// ellipses whose semi-axes along u and v are inner_m and outer_m.
void appendRing(const Eigen::Vector3f& centre_m, const Eigen::Vector3f& u, const Eigen::Vector3f& v,
                const Eigen::Vector2f& inner_m, const Eigen::Vector2f& outer_m, int sides, const Eigen::Vector3f& normal,
                const Eigen::Vector4f& colour, MeshData& mesh);
void appendSphere(const Eigen::Vector3f& centre_m, float radius_m, int segments, const Eigen::Vector4f& colour,
                  MeshData& mesh);
// An axis-aligned box.
void appendBox(const Eigen::Vector3f& centre_m, const Eigen::Vector3f& halfSize_m, const Eigen::Vector4f& colour,
               MeshData& mesh);
// A box whose edges lie along the columns of `axes` (orthonormal, right-handed), halfSize_m[i]
// from the centre along column i.
void appendBox(const Eigen::Vector3f& centre_m, const Eigen::Matrix3f& axes, const Eigen::Vector3f& halfSize_m,
               const Eigen::Vector4f& colour, MeshData& mesh);

}  // namespace buoysim
