// The implicit method with the second-order block structure (OdeProblem::kinematicBlockSize)
// against the plain band solver and a tight explicit reference, on a stiff damped chain.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/solver/kinematic_block_solver.hpp"
#include "core/solver/kinematic_matrix.hpp"
#include "core/solver/ode.hpp"

namespace buoysim {
namespace {

// A chain of masses in 2-D with stiff springs to their neighbours and to fixed ends, and a
// soft nonlinear pull; state per mass [x, z, vx, vz]. Stiffness ratio ~1e4.
// With headReach, mass 0 also hangs from mass 2 by a spring that acts on mass 0 alone (as a
// rigid body at the head of a line feels the pull of the line's first free node).
OdeProblem springChain(int masses, int blockSize, bool headReach = false) {
  OdeProblem problem;
  problem.dimension = 4 * masses;
  problem.lowerBandwidth = headReach ? 11 : 7;
  problem.upperBandwidth = headReach ? 11 : 7;
  problem.kinematicBlockSize = blockSize;
  problem.kinematicHeadReach = headReach && blockSize > 0;
  problem.rhs = [masses, headReach](double t, std::span<const double> y, std::span<double> dydt) {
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
        if (headReach && i == 0) dydt[2 + c] += 2.0e4 * (y[8 + c] - here);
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

TEST(KinematicBlockSolver, AHeadReachAgreesWithTheBandSolver) {
  const int masses = 10;
  long blockSteps = 0, bandSteps = 0;
  const std::vector<double> block =
      finalState(springChain(masses, 2, true), IntegratorMethod::Bdf2, 1e-7, &blockSteps);
  const std::vector<double> band = finalState(springChain(masses, 0, true), IntegratorMethod::Bdf2, 1e-7, &bandSteps);
  const std::vector<double> reference =
      finalState(springChain(masses, 0, true), IntegratorMethod::Dopri5, 1e-11, nullptr);
  const double bandError = maxDifference(band, reference);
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

// A Newton matrix I - gamma J of a chain with general v-row blocks (diagonally dominant, as for
// the small gamma of accurate steps), with or without a head reach.
KinematicMatrix newtonMatrix(int blocks, int half, bool headReach, double gamma) {
  KinematicMatrix m(blocks, half, headReach);
  m.qq = 1.0;
  m.qv = -gamma;
  for (int i = 0; i < blocks; ++i)
    for (int o = 0; o < m.neighbours(i); ++o) {
      const int j = i - 1 + o;
      if (j < 0 || j >= blocks) continue;
      for (int e = 0; e < half * half; ++e) {
        const bool diagonal = o == 1 && e % (half + 1) == 0;
        m.vq(i, o)[e] = -gamma * 40.0 * std::sin(0.37 * (i + 3 * o + 11 * e) + 0.2);
        m.vv(i, o)[e] = (diagonal ? 1.0 : 0.0) - gamma * 9.0 * std::cos(0.53 * (i + 5 * o + 7 * e));
      }
    }
  return m;
}

TEST(KinematicBlockFactorisation, SolvesChainsWithAndWithoutAHeadReach) {
  for (int variant = 0; variant < 6; ++variant) {
    const int half = 1 + variant % 3;
    const bool headReach = variant >= 3;
    const int blocks = 7;
    const KinematicMatrix m = newtonMatrix(blocks, half, headReach, 0.02);
    const int n = m.dimension();
    std::vector<double> b(n), x(n), mx(n);
    for (int r = 0; r < n; ++r) b[r] = std::cos(0.7 * r) + 0.1 * r;
    KinematicBlockFactorisation factorisation(blocks, half, headReach);
    ASSERT_TRUE(factorisation.factor(m));
    factorisation.solve(b.data(), x.data());
    m.multiply(x.data(), mx.data());
    // The head reach's block is far from negligible: leaving it out of the elimination
    // leaves residuals of order 0.1.
    if (headReach) {
      EXPECT_GT(std::abs(m.vq(0, KinematicMatrix::kHeadReach)[0]), 0.1);
    }
    for (int r = 0; r < n; ++r) EXPECT_NEAR(mx[r], b[r], 1e-12) << "half " << half << " row " << r;
  }
}

TEST(KinematicBlockFactorisation, RefusesAMatrixOfAnotherShape) {
  KinematicBlockFactorisation factorisation(5, 3, false);
  EXPECT_FALSE(factorisation.factor(newtonMatrix(5, 3, true, 0.02)));
}

}  // namespace
}  // namespace buoysim
