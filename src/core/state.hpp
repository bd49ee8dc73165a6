// The mutable part of a simulation: time, the ODE state vector and the rope's memory.
#pragma once

#include <vector>

#include "model.hpp"
#include "ocean.hpp"

namespace buoysim {

// Layout of the ODE state y (size 4n), interleaved per free node so that the Jacobian is
// banded (each node couples only to its neighbours): y[4i..4i+3] = X_i, Z_i, dX_i/dt, dZ_i/dt.
struct StateLayout {
  static constexpr int kPerNode = 4;
  static constexpr int kX = 0, kZ = 1, kVX = 2, kVZ = 3;
  // Half-bandwidth of df/dy in this layout: node i depends on nodes i-1..i+1.
  static constexpr int kBandwidth = 2 * kPerNode - 1;
};

struct State {
  double time_s = 0.0;
  std::vector<double> y;  // see StateLayout
  // Largest strain each element has reached (hysteresis memory, eq. 4-10). History, not
  // an ODE state: changed only between accepted integration steps.
  std::vector<double> maxStrain;

  Vec2 position_m(const Model& model, int node) const;  // node n = anchor
  Vec2 velocity_m_s(const Model& model, int node) const;
};

}  // namespace buoysim
