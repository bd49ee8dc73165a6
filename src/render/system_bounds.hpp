// What the camera must show and the drawn sea must cover, in the world frame (metres;
// x = X north, y up = -Z, z = Y east): points of the moored system at a reference frame,
// with room for the buoy's motion in the waves, and their bounding box. Built from world
// points only, so it frames a line lying in any horizontal direction.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "core/frame.hpp"
#include "core/model/model.hpp"

namespace buoysim {

struct SystemBounds {
  std::vector<Eigen::Vector3f> points_m;
  Eigen::Vector3f min_m = Eigen::Vector3f::Zero();  // the points' box
  Eigen::Vector3f max_m = Eigen::Vector3f::Zero();

  Eigen::Vector3f centre_m() const { return 0.5f * (min_m + max_m); }
  Eigen::Vector3f size_m() const { return max_m - min_m; }
};

// The bounds of these points (at least one).
SystemBounds boundsOf(std::vector<Eigen::Vector3f> points_m);

// The rope's nodes, the anchor block, and the buoy's hull and mast top widened by the wave
// amplitude (its surge and heave) at `reference` (normally the static equilibrium); and the
// buoy the same way at each of buoyPositions_m (world, its node 0: e.g. the extremes of its
// track over a video, so that a buoy swinging round its anchor stays in the picture). A spar
// from its keel to its top at the reference's attitude, there and with its padeye at each of
// buoyPositions_m.
SystemBounds systemBounds(const Model& model, const Frame& reference, double waveAmplitude_m,
                          std::span<const Eigen::Vector3f> buoyPositions_m = {});

}  // namespace buoysim
