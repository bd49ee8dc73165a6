// Where the moored float meets the sea, for the renderer: the point that the camera rig's
// follow distance is sized from, the top a crest may hide, and where the hull pierces the
// surface (the drawn sea is held on the simulated elevation there, and its foam ring drawn),
// for the point buoy at its node and for a spar where its axis meets the water.
#pragma once

#include <Eigen/Core>

#include "core/frame.hpp"
#include "core/model/model.hpp"
#include "render/surface_field.hpp"
#include "render/surface_patch.hpp"

namespace buoysim {

// What sets the follow camera's distance (CameraRig): the point buoy's hull height; a spar's
// larger part, above or below the waterline it has in the reference frame, which the camera
// orbits.
double followSize_m(const Model& model, const Frame& reference, const SurfaceField& sea);

// The top of what floats: the point buoy's hull top, a spar's highest point along its axis.
Eigen::Vector3f floatTop(const Model& model, const Frame& frame);

// Where the hull pierces the sea and how fast it moves through it there: the point buoy at its
// node, a spar where its axis meets the water (its radius there; none when the axis's waterline
// leaves the hull).
struct HullWaterline {
  SurfacePatch::Waterline point;
  double radius_m = 0.0;
  double hullRise_m_s = 0.0;  // of the hull, up
};

HullWaterline hullWaterline(const Model& model, const Frame& frame, const SurfaceField& sea);

}  // namespace buoysim
