// The sea at a spar's hull at one instant (MODEL.md "The buoy as a rigid body"): where its axis
// pierces the surface (spar_waterline.hpp), and the water's motion — velocity with the current,
// acceleration, the waves' dynamic pressure — at the midpoint of the wet part of every strip that
// starts under that waterline and at every face under it: all that sparLoad (spar_loads.hpp)
// reads of the sea's kinematics, in one pass along the axis (Ocean::waterMotionsAlongAxis, the
// points in height order). The dynamics samples it once per right-hand side; the Jacobian's
// differences (spar_jacobian.hpp) hold it while they move the body, as the line's Jacobian
// holds the water's velocity at its nodes (jacobian.hpp).
#pragma once

#include <algorithm>
#include <vector>

#include "core/body/spar_model.hpp"
#include "core/body/spar_pose.hpp"
#include "core/body/spar_waterline.hpp"
#include "core/sea/ocean.hpp"

namespace buoysim {

struct SparWater {
  AxisWaterline waterline;
  // Strips 0 .. wetStrips - 1 (numbered from the keel up: SparCylinder::firstStrip) start under
  // the waterline, faces 0 .. wetFaces - 1 (SparModel::faces, in height order) lie under it.
  int wetStrips = 0, wetFaces = 0;
  std::vector<Ocean::WaterMotion> strips, faces;  // the hull's sizes; the wet ones' hold the sea's motion

  // Strip g's, or for a strip above those sampled (the body moved since), the highest sampled
  // one's: the water at the waterline; a face likewise. Still water when nothing was sampled.
  const Ocean::WaterMotion& strip(int g) const;
  const Ocean::WaterMotion& face(int f) const;

  // sampleSparWater's scratch.
  std::vector<double> heights_m;
  std::vector<Ocean::WaterMotion> motions;
  std::vector<int> slots;  // per sampled point: strip g >= 0, or face -1 - f
  SeaAxisScratch sea;
};

// The wet part of strip [a, b] under a waterline at height w above the keel: its end min(b, w)
// (no wet part when it is <= a) and its midpoint; the same numbers for sampling and for loads.
struct WetStrip {
  double base_m = 0.0, wetEnd_m = 0.0;
  double midpoint_m() const { return 0.5 * (base_m + wetEnd_m); }
  double length_m() const { return wetEnd_m - base_m; }
};
inline WetStrip wetStrip(double base_m, double top_m, double waterline_m) {
  return {base_m, std::clamp(waterline_m, base_m, top_m)};
}

// Strip i of a cylinder: [base + i l, base + i l + l], l its strips' length.
inline double stripLength_m(const SparCylinder& cylinder) {
  return (cylinder.top_m - cylinder.base_m) / cylinder.strips;
}

// Fills `water` for the spar at `pose` at t_s (reusing its storage).
void sampleSparWater(const SparModel& spar, const Ocean& ocean, double t_s, const SparPose& pose, SparWater& water);

}  // namespace buoysim
