// The generalised-alpha integrator (generalized_alpha.hpp) against what Chung & Hulbert (1993)
// prove of it: second-order accuracy on a resolved oscillator, the spectral radius rho_inf per
// step on one the step does not resolve (energy kept at rho_inf = 1), the outputs and step
// callbacks of every integrator, and on the paper's system the statistics of the BDF run.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <span>
#include <vector>

#include "core/model/model.hpp"
#include "core/simulation.hpp"
#include "core/solver/ode.hpp"
#include "core/statics/statics.hpp"
#include "analysis/statistics.hpp"
#include "integrator_harness.hpp"
#include "test_models.hpp"

namespace buoysim {
namespace {

// q'' = -w^2 q as a one-block chain [q, v] (kinematicBlockSize 1), its Jacobian exact.
OdeProblem oscillatorChain(double omega_rad_s) {
  OdeProblem problem;
  problem.dimension = 2;
  problem.kinematicBlockSize = 1;
  problem.rhs = [omega_rad_s](double, std::span<const double> y, std::span<double> dydt) {
    dydt[0] = y[1];
    dydt[1] = -omega_rad_s * omega_rad_s * y[0];
  };
  problem.kinematicJacobian = [omega_rad_s](double, std::span<const double>, KinematicMatrix& jacobian) {
    *jacobian.vq(0, 1) = -omega_rad_s * omega_rad_s;
  };
  return problem;
}

IntegratorSettings alphaSettings(double step_s, double rhoInfinity) {
  IntegratorSettings settings;
  settings.method = IntegratorMethod::GeneralizedAlpha;
  settings.fixedStep_s = step_s;
  settings.rhoInfinity = rhoInfinity;
  settings.rtol = 1e-9;  // Newton's tolerance: tight, and above the round-off of a 1e3 rad/s mode
  settings.atol = 1e-9;
  return settings;
}

double errorAtTen(double step_s, double rhoInfinity) {
  const test::RunRecord r = test::run(oscillatorChain(1.0), alphaSettings(step_s, rhoInfinity), 0.0, {0.0, 1.0}, {10.0});
  return std::hypot(r.outputs.back()[0] - std::sin(10.0), r.outputs.back()[1] - std::cos(10.0));
}

TEST(GeneralizedAlpha, IsSecondOrderOnAResolvedOscillator) {
  for (const double rho : {1.0, 0.8, 0.5, 0.0}) {
    const double coarse = errorAtTen(0.02, rho), fine = errorAtTen(0.01, rho);
    SCOPED_TRACE(rho);
    EXPECT_NEAR(coarse / fine, 4.0, 0.2) << coarse << " then " << fine;
    EXPECT_LT(fine, 1e-3);
  }
}

// A mode 1000 times faster than the step: each step multiplies its amplitude by about rho_inf,
// and by exactly 1 for the trapezoidal rule (rho_inf = 1), whose energy it keeps.
TEST(GeneralizedAlpha, DampsAnUnresolvedModeByRhoInfinityPerStep) {
  const double omega_rad_s = 1.0e3, step_s = 1.0;
  for (const double rho : {0.0, 0.3, 0.8, 1.0}) {
    std::vector<double> times;
    for (int i = 1; i <= 40; ++i) times.push_back(i * step_s);
    const test::RunRecord r = test::run(oscillatorChain(omega_rad_s), alphaSettings(step_s, rho), 0.0, {1.0, 0.0}, times);
    ASSERT_EQ(r.stepStates.size(), 40u);
    const auto energy = [&](const std::vector<double>& y) {
      return 0.5 * (y[1] * y[1] + omega_rad_s * omega_rad_s * y[0] * y[0]);
    };
    // The amplitude's decay per step over steps 20-40, after the start's transient.
    const double ratio = std::pow(std::sqrt(energy(r.stepStates[39]) / energy(r.stepStates[19])), 1.0 / 20.0);
    SCOPED_TRACE(rho);
    if (rho == 1.0) {
      EXPECT_NEAR(energy(r.stepStates[39]), energy({1.0, 0.0}), 1e-9 * energy({1.0, 0.0}));
    } else {
      // -rho_inf is a double eigenvalue at infinity: the amplitude goes as n rho^n, so over
      // steps 20 to 40 it falls by rho^20 times 40 / 20.
      EXPECT_NEAR(ratio, rho * std::pow(2.0, 1.0 / 20.0), 0.015);
    }
  }
}

TEST(GeneralizedAlpha, OutputsAtTheRequestedTimesAndOneOnStepPerStep) {
  const std::vector<double> times = {0.0, 0.013, 0.5, 0.505, 1.0};
  const test::RunRecord r = test::run(oscillatorChain(2.0), alphaSettings(0.01, 0.8), 0.0, {0.0, 2.0}, times);
  EXPECT_EQ(r.outputTimes_s, times);
  EXPECT_EQ(r.stepTimes_s.size(), 100u);
  EXPECT_DOUBLE_EQ(r.stepTimes_s.back(), 1.0);
  EXPECT_DOUBLE_EQ(r.returned_s, 1.0);
  for (std::size_t i = 0; i < times.size(); ++i) {
    EXPECT_NEAR(r.outputs[i][0], std::sin(2.0 * times[i]), 1e-3) << times[i];
    EXPECT_NEAR(r.outputs[i][1], 2.0 * std::cos(2.0 * times[i]), 2e-3) << times[i];
  }
}

TEST(GeneralizedAlpha, RefusesWhatItCannotIntegrate) {
  EXPECT_THROW(makeIntegrator(test::oscillator(), alphaSettings(0.01, 0.8)), std::invalid_argument)
      << "not a block chain";
  EXPECT_THROW(makeIntegrator(oscillatorChain(1.0), alphaSettings(0.0, 0.8)), std::invalid_argument) << "no step";
  EXPECT_THROW(makeIntegrator(oscillatorChain(1.0), alphaSettings(0.01, 1.5)), std::invalid_argument) << "rho > 1";
}

// The paper's buoy at 10 ms steps (60,000 for 600 s, against BDF2's 16,310 adaptive ones):
// the top tension's statistics within 0.1 % of the BDF2 run at the scene's tolerance.
TEST(GeneralizedAlpha, PaperSystemMatchesTheBdfStatistics) {
  const Model model(testing::paperModelDef());
  const StaticsResult statics = solveStatics(model);
  ASSERT_TRUE(statics.converged);
  const auto statisticsWith = [&](const IntegratorDef& integrator) {
    SimulationDef simulation;
    simulation.duration_s = 300.0;
    simulation.analysis_start_s = 100.0;
    simulation.integrator = integrator;
    RunningStatistics top;
    const SimulationResult result = simulate(model, simulation, statics.state, outputGrid(simulation), [&](const Frame& f) {
      if (f.time_s >= simulation.analysis_start_s) top.add(f.topTension_N());
      return true;
    });
    EXPECT_EQ(result.status, RunStatus::Completed) << result.failure;
    return top;
  };
  IntegratorDef alpha;
  alpha.method = IntegratorMethod::GeneralizedAlpha;
  alpha.step_s = 0.01;
  const RunningStatistics bdf = statisticsWith(IntegratorDef{}), ga = statisticsWith(alpha);
  EXPECT_NEAR(ga.mean(), bdf.mean(), 1e-3 * bdf.mean());
  EXPECT_NEAR(ga.max(), bdf.max(), 1e-3 * bdf.max());
  EXPECT_NEAR(ga.min(), bdf.min(), 1e-3 * bdf.min());
  EXPECT_NEAR(ga.standardDeviation(), bdf.standardDeviation(), 1e-3 * bdf.standardDeviation());
}

}  // namespace
}  // namespace buoysim
