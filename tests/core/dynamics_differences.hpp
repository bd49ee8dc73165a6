// The reference the analytic Jacobians are tested against (test_jacobian.cpp, test_spar_jacobian.cpp):
// forward differences of a Dynamics' whole right-hand side (difference_jacobian.hpp).
#pragma once

#include <span>
#include <vector>

#include "core/line/dynamics.hpp"
#include "core/solver/difference_jacobian.hpp"
#include "core/solver/kinematic_matrix.hpp"

namespace buoysim::testing {

// Fills `difference` (shaped as the state's matrix) at (t, y) with the strain memory frozen at
// maxStrain; false when a perturbed right-hand side was not finite.
inline bool differencesOfDynamics(Dynamics& dynamics, double t_s, const std::vector<double>& y,
                                  const std::vector<double>& maxStrain, KinematicMatrix& difference) {
  const RhsFunction rhs = [&](double t, std::span<const double> state, std::span<double> dydt) {
    dynamics.derivatives(t, state, maxStrain, dydt);
  };
  std::vector<double> f0(y.size()), perturbed(y.size()), f1(y.size());
  rhs(t_s, y, f0);
  return differenceKinematicJacobian(rhs, t_s, y, f0, difference, perturbed, f1);
}

}  // namespace buoysim::testing
