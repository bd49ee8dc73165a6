// The force buffer the right-hand-side stages add into: one 3-D force per node (N, Z down).
#pragma once

#include <vector>

#include "core/vec3.hpp"

namespace buoysim {

struct NodeForces {
  std::vector<Vec3> force_N;  // per node 0..n; node n (anchor) collects the anchor's load

  void resize(int nodes) { force_N.assign(nodes, Vec3::Zero()); }
  void add(int node, const Vec3& f_N) { force_N[node] += f_N; }
};

}  // namespace buoysim
