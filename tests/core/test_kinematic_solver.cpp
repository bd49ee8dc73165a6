// The implicit method with the second-order block structure (OdeProblem::kinematicBlockSize)
// against the plain band solver and a tight explicit reference, on a stiff damped chain.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/solver/ode.hpp"

namespace buoysim {
namespace {

// A chain of masses in 2-D with stiff springs to their neighbours and to fixed ends, and a
// soft nonlinear pull; state per mass [x, z, vx, vz]. Stiffness ratio ~1e4.
OdeProblem springChain(int masses, int blockSize) {
  OdeProblem problem;
  problem.dimension = 4 * masses;
  problem.lowerBandwidth = 7;
  problem.upperBandwidth = 7;
  problem.kinematicBlockSize = blockSize;
  problem.rhs = [masses](double t, std::span<const double> y, std::span<double> dydt) {
    const double stiffness = 4.0e4, damping = 2.0, pull = 1.0;
    for (int i = 0; i < masses; ++i) {
      for (int c = 0; c < 2; ++c) {
        const double left = i > 0 ? y[4 * (i - 1) + c] : 0.0;
        const double right = i + 1 < masses ? y[4 * (i + 1) + c] : 0.0;
        const double here = y[4 * i + c];
        const double velocity = y[4 * i + 2 + c];
        dydt[4 * i + c] = velocity;
        dydt[4 * i + 2 + c] = stiffness * (left + right - 2.0 * here) - damping * velocity -
                              pull * std::sin(here) + (c == 0 ? std::cos(0.7 * t) : 0.0);
      }
    }
  };
  return problem;
}

std::vector<double> finalState(const OdeProblem& problem, IntegratorMethod method, double tol, long* steps) {
  IntegratorSettings settings;
  settings.method = method;
  settings.rtol = tol;
  settings.atol = tol;
  auto integrator = makeIntegrator(problem, settings);
  std::vector<double> y0(problem.dimension, 0.0);
  for (int i = 0; i < problem.dimension / 4; ++i) y0[4 * i + 1] = std::sin(0.3 * i);  // a z-displacement
  std::vector<double> result;
  const double times[] = {0.0, 5.0};
  integrator->integrate(0.0, y0, times, {}, [&](double t, std::span<const double> y) {
    if (t > 0.0) result.assign(y.begin(), y.end());
    return true;
  });
  if (steps) *steps = integrator->stats().acceptedSteps;
  return result;
}

double maxDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

TEST(KinematicBlockSolver, AgreesWithTheBandSolverAndTheReference) {
  const int masses = 16;
  long blockSteps = 0, bandSteps = 0;
  const std::vector<double> block = finalState(springChain(masses, 2), IntegratorMethod::Bdf2, 1e-7, &blockSteps);
  const std::vector<double> band = finalState(springChain(masses, 0), IntegratorMethod::Bdf2, 1e-7, &bandSteps);
  const std::vector<double> reference = finalState(springChain(masses, 0), IntegratorMethod::Dopri5, 1e-11, nullptr);
  ASSERT_EQ(block.size(), reference.size());
  // Both solve the same Newton systems (up to rounding and the Jacobian's differencing),
  // so they agree with each other far better than either agrees with the exact solution.
  const double blockError = maxDifference(block, reference);
  const double bandError = maxDifference(band, reference);
  EXPECT_LT(blockError, 2.0 * bandError);
  EXPECT_LT(maxDifference(block, band), 0.2 * bandError);
  EXPECT_NEAR(static_cast<double>(blockSteps), static_cast<double>(bandSteps), 0.05 * static_cast<double>(bandSteps));
}

TEST(KinematicBlockSolver, ErrorFallsWithTheTolerance) {
  const int masses = 12;
  const OdeProblem problem = springChain(masses, 2);
  const std::vector<double> reference = finalState(springChain(masses, 0), IntegratorMethod::Dopri5, 1e-11, nullptr);
  const double loose = maxDifference(finalState(problem, IntegratorMethod::Bdf2, 1e-5, nullptr), reference);
  const double tight = maxDifference(finalState(problem, IntegratorMethod::Bdf2, 1e-8, nullptr), reference);
  EXPECT_LT(tight, 0.05 * loose);
}

}  // namespace
}  // namespace buoysim
