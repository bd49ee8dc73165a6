// Stage 1 of the right-hand side: geometry and relative velocities of nodes and elements.
#pragma once

#include <span>
#include <vector>

#include "core/model/model.hpp"
#include "core/sea/ocean.hpp"

namespace buoysim {

struct Kinematics {
  // Per node i = 0..n (node n = anchor, at rest).
  std::vector<Vec3> position_m, velocity_m_s;
  std::vector<Vec3> waterVelocity_m_s;  // U_water at the node (eq. 21)
  SeaCache seaCache;                     // an irregular sea's shared work between calls (no physics)
  // Per element e = 0..n-1, joining node e to node e+1.
  std::vector<Vec3> tangent;             // unit vector towards the anchor
  std::vector<double> length_m;          // stretched length L
  std::vector<double> strain;            // (L - L0) / L0 (eq. 6, 12)
  std::vector<double> strainRate_1_s;    // t . (v_{e+1} - v_e) / L0 (eq. 14)
  std::vector<Vec3> relativeVelocity_m_s;  // water minus rope velocity at the midpoint

  void resize(int elements);
};

// reads: model geometry (and a prescribed top's motion at t_s), ocean, y (StateLayout, after a
// spar's head block);
// writes: every field of kin.
void computeKinematics(const Model& model, const Ocean& ocean, double t_s, std::span<const double> y,
                       Kinematics& kin);

// Element strains only (positions from y, anchor fixed, a prescribed top where its motion is
// at t_s): the hysteresis update's input.
void computeStrains(const Model& model, double t_s, std::span<const double> y, std::span<double> strain);

// Element e's strain and strain rate at (t_s, y) from its two ends alone, with the operations of
// computeKinematics (so the same bits): one element's tension between output frames.
struct ElementStretch {
  double strain = 0.0;
  double strainRate_1_s = 0.0;
};
ElementStretch elementStretch(const Model& model, double t_s, std::span<const double> y, int e);

}  // namespace buoysim
