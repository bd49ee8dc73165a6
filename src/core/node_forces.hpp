// The force buffer the right-hand-side stages add into: one 2-D force per node (N, Z down).
#pragma once

#include <vector>

namespace buoysim {

struct NodeForces {
  std::vector<double> x_N;  // per node 0..n; node n (anchor) collects the anchor's load
  std::vector<double> z_N;

  void resize(int nodes) {
    x_N.assign(nodes, 0.0);
    z_N.assign(nodes, 0.0);
  }
  void add(int node, double fx_N, double fz_N) {
    x_N[node] += fx_N;
    z_N[node] += fz_N;
  }
};

}  // namespace buoysim
