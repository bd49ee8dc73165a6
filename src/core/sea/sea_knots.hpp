// Interpolated kinematics of an irregular sea: the wave grid of MoorDyn and SeaState, made to
// follow the line (MODEL.md "Irregular seas", speed). Exact sums cost every node every
// component on every right-hand side; here each node keeps, at an anchor point of a grid
// near it (x_a, y_a, Z'_a in Wheeler-stretched depth) and at knot times t_k = k dt, the sums
// of eta, the velocity, their time derivatives and their spatial gradients. Between knots
// the values are cubic Hermite in time (from the values and time derivatives) and the
// gradients linear; from the anchor to the node, a first-order Taylor step. A knot depends
// on its anchor and time alone, so the result is a function of (position, t): no history.
//
// Steps: dt = 0.2 / omega_max and an anchor grid of 0.025 / k_max: the Hermite remainder is
// (omega dt)^4 / 384 < 5e-6 and the Taylor one (k |offset|)^2 / 2 < 2.4e-4 for the shortest,
// least energetic component; over a storm spectrum the velocity's RMS error is 6e-6 of the
// waves' (test_sea_knots). Cost: a knot sums 19 quantities per component, once per node and
// dt (and when a node changes anchor), against 2 per component and right-hand side exactly.
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

#include "core/vec3.hpp"

namespace buoysim {

// The sums at one anchor point and one knot time, before the ramp.
struct SeaKnot {
  long long k = 0;
  bool valid = false;
  double eta_m = 0.0, etaRate_m_s = 0.0;  // eta and d eta / dt
  double etaSlopeX = 0.0, etaSlopeY = 0.0;  // d eta / dx, d eta / dy
  Vec3 velocity_m_s = Vec3::Zero();
  Vec3 acceleration_m_s2 = Vec3::Zero();  // the partial du/dt at the anchor
  Eigen::Matrix3d gradient_1_s = Eigen::Matrix3d::Zero();  // d u_i / d(x, y, Z')_j
};

// A SeaCache's share for the interpolated kinematics.
struct SeaKnotCache {
  struct NodeKnots {
    std::array<SeaKnot, 2> slot;  // the two knots about the last time asked for
  };
  std::vector<NodeKnots> nodes;
  struct TimePhases {
    long long k = 0;
    bool valid = false;
    std::vector<double> cos, sin;  // of phi_j - omega_j t_k
  };
  std::array<TimePhases, 4> times;  // a few recent knot times, shared by the nodes
  size_t nextTime = 0;
};

}  // namespace buoysim
