// The mutable part of a simulation: time, the ODE state vector and the rope's memory.
#pragma once

#include <span>
#include <vector>

#include "core/model/model.hpp"
#include "core/vec3.hpp"

namespace buoysim {

// Layout of the ODE state y (size 6n), interleaved per free node so that the Jacobian is
// banded (each node couples only to its neighbours):
// y[6i..6i+5] = X_i, Y_i, Z_i, dX_i/dt, dY_i/dt, dZ_i/dt.
struct StateLayout {
  static constexpr int kPerNode = 6;
  static constexpr int kX = 0, kY = 1, kZ = 2, kVX = 3, kVY = 4, kVZ = 5;
  // Half-bandwidth of df/dy in this layout: node i depends on nodes i-1..i+1.
  static constexpr int kBandwidth = 2 * kPerNode - 1;

  static Vec3 position(std::span<const double> y, int node) {
    const double* p = &y[kPerNode * node];
    return {p[kX], p[kY], p[kZ]};
  }
  static Vec3 velocity(std::span<const double> y, int node) {
    const double* p = &y[kPerNode * node];
    return {p[kVX], p[kVY], p[kVZ]};
  }
  static void setPosition(std::span<double> y, int node, const Vec3& position_m) {
    double* p = &y[kPerNode * node];
    p[kX] = position_m.x();
    p[kY] = position_m.y();
    p[kZ] = position_m.z();
  }
  static void setVelocity(std::span<double> y, int node, const Vec3& velocity_m_s) {
    double* p = &y[kPerNode * node];
    p[kVX] = velocity_m_s.x();
    p[kVY] = velocity_m_s.y();
    p[kVZ] = velocity_m_s.z();
  }
};

// The line's part of the state (node 0 on): all of it, or what follows a spar's head block.
inline std::span<const double> lineState(const Model& model, std::span<const double> y) {
  return y.subspan(static_cast<std::size_t>(model.lineStateOffset()));
}
inline std::span<double> lineState(const Model& model, std::span<double> y) {
  return y.subspan(static_cast<std::size_t>(model.lineStateOffset()));
}
inline std::span<double> lineState(const Model& model, std::vector<double>& y) {
  return lineState(model, std::span<double>(y));
}
inline std::span<const double> lineState(const Model& model, const std::vector<double>& y) {
  return lineState(model, std::span<const double>(y));
}

// A sinker's friction history (sinker_contact.hpp): where the bed holds the base, and how far it has slid. Changed
// only between accepted steps, like the rope's strain memory.
struct SinkerMemory {
  double holdX_m = 0.0;
  double holdY_m = 0.0;
  double slid_m = 0.0;  // total drag distance: the length of the hold point's path
};

struct State {
  double time_s = 0.0;
  std::vector<double> y;  // see StateLayout
  // Largest strain each element has reached (hysteresis memory, eq. 4-10). History, not
  // an ODE state: changed only between accepted integration steps.
  std::vector<double> maxStrain;
  SinkerMemory sinker;  // with a sinker: where the bed holds it, and how far it has slid

  Vec3 position_m(const Model& model, int node) const;  // node n = anchor
  Vec3 velocity_m_s(const Model& model, int node) const;
};

}  // namespace buoysim
