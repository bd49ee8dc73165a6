#include "core/solver/difference_jacobian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace buoysim {

bool differenceKinematicJacobian(const RhsFunction& rhs, double t_s, std::span<const double> y,
                                 std::span<const double> f0, KinematicMatrix& jacobian, std::span<double> perturbed,
                                 std::span<double> f1, long* rhsCalls) {
  const int k = jacobian.half();
  const int width = 2 * k;
  const int blocks = jacobian.blocks();
  jacobian.setZero();
  jacobian.qv = 1.0;  // dq/dt = v
  const double root = std::sqrt(std::numeric_limits<double>::epsilon());
  for (int colour = 0; colour < 3; ++colour) {
    for (int component = 0; component < width; ++component) {
      std::copy(y.begin(), y.end(), perturbed.begin());
      for (int j = colour; j < blocks; j += 3) {
        const int column = width * j + component;
        perturbed[column] += root * std::max(std::abs(y[column]), 1e-3);
      }
      rhs(t_s, perturbed, f1);
      if (rhsCalls) ++*rhsCalls;
      for (double value : f1)
        if (!std::isfinite(value)) return false;
      const bool positionColumn = component < k;
      const int c = component % k;
      for (int j = colour; j < blocks; j += 3) {
        const int column = width * j + component;
        const double increment = perturbed[column] - y[column];
        // The rows that depend on block j: its neighbours, and block 0 for j = 2 with a head reach.
        const int first = jacobian.headReach() && j == 2 ? 0 : std::max(0, j - 1);
        for (int i = first; i <= std::min(blocks - 1, j + 1); ++i) {
          double* block = positionColumn ? jacobian.vq(i, j - i + 1) : jacobian.vv(i, j - i + 1);
          for (int r = 0; r < k; ++r) {
            const int row = width * i + k + r;
            block[r * k + c] = (f1[row] - f0[row]) / increment;
          }
        }
      }
    }
  }
  return true;
}

}  // namespace buoysim
