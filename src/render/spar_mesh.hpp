// A spar buoy drawn at its pose (Frame::Spar; core/body/spar_pose.hpp), in the world frame of
// system_mesh.hpp. From the keel up, each cylinder is a wall (in short rings, so that the water's
// per-vertex optics and the waterline follow the hull), closed by the keel's disc, the annuli
// where the diameter steps and the top's disc; the cylinders below the widest (the tail) are
// dark, the widest (the float, sparDeck) and those above it in the mark's yellow. The
// superstructure is a square day-mark board of its area at its centre height, in the plane of
// the axis and the body's x axis, so that it turns with the yaw; where the board or the lantern
// stands above the hull a mast carries it. The lantern sits at light.height_m, lit or dark as
// its character says (SystemLook::lightOn); the padeye, where the line leaves (node 0), is a
// shackle, with a bridle rod from the keel when it hangs below it. The foam round the hull where
// its axis pierces the sea is the sea's (frame_renderer.cpp, foam.glsl), as the point buoy's.
#pragma once

#include <Eigen/Core>

#include "core/frame.hpp"
#include "core/model/model.hpp"
#include "core/vec3.hpp"
#include "render/surface_field.hpp"
#include "render/system_mesh.hpp"

namespace buoysim {

// A spar's pose in the physics frame (X, Y, Z down).
struct SparPlacement {
  Vec3 keel_m = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();  // body -> world, R = Rz(yaw) Ry(pitch) Rx(roll)

  Vec3 axis() const { return -rotation.col(2); }  // e, up the hull
  Vec3 point_m(double s_m) const { return keel_m + s_m * axis(); }
};

// The frame's pose: its keel and its angles (the axis is R's, -R z). A frame without one (a
// spar's run replayed from its node positions, which hold no attitude) stands upright and
// unturned on its padeye at node 0.
SparPlacement sparPlacement(const SparModel& spar, const Frame& frame);

// Where the axis pierces the drawn sea at t_s, above the keel (spar_waterline.hpp; unclamped).
double sparWaterline_m(const SparPlacement& placement, const SurfaceField& sea, double t_s);

// The follow camera's centre: the axis's waterline point, within the hull.
Eigen::Vector3f sparWaterlinePoint(const SparModel& spar, const SparPlacement& placement, const SurfaceField& sea,
                                   double t_s);

// From the keel to the top of whatever stands highest: the hull, the day-mark or the lantern.
double sparHeight_m(const SparModel& spar);

// The lantern's drawn radius: a marine lantern's, or a few pixels when that would be less.
float lanternRadius_m(const SystemLook& look);

void appendSpar(const SparModel& spar, const SparPlacement& placement, const SystemLook& look, SystemMeshes& meshes);

}  // namespace buoysim
