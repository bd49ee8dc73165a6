// The glow of a lit lantern: a square facing the camera, centred on the lamp, which halo.frag
// fills with a falloff from the lamp out to the square's inscribed circle, added onto the
// picture. A bright lamp's glare is the scatter in the eye or the lens, over whatever lies round
// the lamp in the picture: it is drawn after the solids, without the depth test.
#pragma once

#include <Eigen/Core>

#include "render/camera.hpp"
#include "render/mesh_data.hpp"

namespace buoysim {

// The square of side 2 radius_m through centre_m, facing the camera of `view`.
void appendHalo(const Eigen::Vector3f& centre_m, float radius_m, const CameraView& view, const Eigen::Vector4f& colour,
                MeshData& mesh);

}  // namespace buoysim
