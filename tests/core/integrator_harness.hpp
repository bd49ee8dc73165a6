// Problems with known solutions and a recording run, shared by the integrator tests
// (test_explicit_rk.cpp, test_integrators.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/solver/ode.hpp"

namespace buoysim::test {

// q' = p, p' = -q (y'' = -y): q = sin t, p = cos t.
inline OdeProblem oscillator() {
  OdeProblem problem;
  problem.dimension = 2;
  problem.rhs = [](double, std::span<const double> y, std::span<double> dydt) {
    dydt[0] = y[1];
    dydt[1] = -y[0];
  };
  return problem;
}
inline std::vector<double> oscillatorExact(double t_s) { return {std::sin(t_s), std::cos(t_s)}; }

// y' = -2 t y^2, y(0) = 1: y = 1 / (1 + t^2). Nonlinear and non-autonomous, so that the
// order conditions of the nonlinear trees are exercised, not only those of linear problems.
inline OdeProblem riccati() {
  OdeProblem problem;
  problem.dimension = 1;
  problem.rhs = [](double t_s, std::span<const double> y, std::span<double> dydt) {
    dydt[0] = -2.0 * t_s * y[0] * y[0];
  };
  return problem;
}
inline std::vector<double> riccatiExact(double t_s) { return {1.0 / (1.0 + t_s * t_s)}; }

// Everything a run reported: each accepted step (onStep) and each output, in order.
struct RunRecord {
  std::vector<double> outputTimes_s, stepTimes_s;
  std::vector<std::vector<double>> outputs, stepStates;
  std::vector<double> lastStepBeforeOutput_s;  // the latest onStep time when each output came
  IntegratorStats stats;
  double returned_s = 0.0;
};

// Integrates problem with settings from (t0_s, y0), recording into a RunRecord.
inline RunRecord run(const OdeProblem& problem, const IntegratorSettings& settings, double t0_s,
                     std::vector<double> y0, const std::vector<double>& outputTimes_s) {
  auto integrator = makeIntegrator(problem, settings);
  RunRecord r;
  r.returned_s = integrator->integrate(
      t0_s, y0, outputTimes_s,
      [&](double t_s, std::span<const double> y) {
        r.stepTimes_s.push_back(t_s);
        r.stepStates.emplace_back(y.begin(), y.end());
      },
      [&](double t_s, std::span<const double> y) {
        r.outputTimes_s.push_back(t_s);
        r.outputs.emplace_back(y.begin(), y.end());
        r.lastStepBeforeOutput_s.push_back(r.stepTimes_s.empty() ? t0_s : r.stepTimes_s.back());
        return true;
      });
  r.stats = integrator->stats();
  return r;
}

// Largest deviation from the exact solution over the given states; `skip` leaves out some.
template <typename Exact>
double maxError(const std::vector<double>& times_s, const std::vector<std::vector<double>>& states,
                Exact exact, const std::vector<bool>& skip = {}) {
  double worst = 0.0;
  for (size_t i = 0; i < states.size(); ++i) {
    if (!skip.empty() && skip[i]) continue;
    const std::vector<double> ref = exact(times_s[i]);
    for (size_t j = 0; j < ref.size(); ++j) worst = std::max(worst, std::abs(states[i][j] - ref[j]));
  }
  return worst;
}

inline std::string methodName(IntegratorMethod method) {
  return method == IntegratorMethod::Dopri5     ? "Dopri5"
         : method == IntegratorMethod::CashKarp ? "CashKarp"
                                                : "Bdf2";
}

// Every step h_s long, without error control (explicit methods only).
inline IntegratorSettings fixedStep(IntegratorMethod method, double h_s) {
  IntegratorSettings s;
  s.method = method;
  s.adaptive = false;
  s.initialStep_s = h_s;
  return s;
}

// Output times 0, dt, ..., count dt.
inline std::vector<double> grid(double dt_s, int count) {
  std::vector<double> times;
  for (int k = 0; k <= count; ++k) times.push_back(k * dt_s);
  return times;
}

}  // namespace buoysim::test
