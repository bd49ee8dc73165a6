// Every integration method through makeIntegrator, on problems with known solutions:
// outputs at exactly the requested times, error against tolerance, step limits, failures and
// exceptions; BDF2 on a stiff banded system.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/solver/cvode_bdf.hpp"
#include "core/solver/ode.hpp"
#include "integrator_harness.hpp"

namespace buoysim::test {
namespace {

// Largest deviation from the exact solution at the outputs.
template <typename Exact>
double outputError(const RunRecord& r, Exact exact) {
  return maxError(r.outputTimes_s, r.outputs, exact);
}

// Error-controlled steps at rtol = atol = tol.
IntegratorSettings adaptive(IntegratorMethod method, double tol = 1e-6) {
  IntegratorSettings s;
  s.method = method;
  s.rtol = s.atol = tol;
  return s;
}

// ---- Adaptive runs, all three methods ----

class AdaptiveTest : public ::testing::TestWithParam<IntegratorMethod> {};

// Runs from t = 0 and returns the StepSizeError that must stop the run.
StepSizeError stepSizeErrorOf(const OdeProblem& problem, IntegratorMethod method, std::vector<double> y0,
                              std::vector<double> outputTimes_s, long maxSteps = 100000000) {
  IntegratorSettings s = adaptive(method);
  s.maxSteps = maxSteps;
  try {
    makeIntegrator(problem, s)->integrate(0.0, y0, outputTimes_s, {}, {});
  } catch (const StepSizeError& e) {
    return e;
  }
  ADD_FAILURE() << "no StepSizeError";
  return StepSizeError("none", std::nan(""));
}

TEST_P(AdaptiveTest, OutputsAtExactlyTheRequestedTimesAndOneOnStepPerAcceptedStep) {
  const auto times = grid(0.1, 100);  // 0 .. 10 s
  const RunRecord r = run(oscillator(), adaptive(GetParam(), 1e-8), 0.0, oscillatorExact(0.0), times);
  EXPECT_EQ(r.returned_s, times.back());
  ASSERT_EQ(r.outputTimes_s.size(), times.size());
  for (size_t i = 0; i < times.size(); ++i) EXPECT_EQ(r.outputTimes_s[i], times[i]) << i;  // bitwise
  EXPECT_EQ(r.outputs[0], oscillatorExact(0.0));  // reported from y0, before any step
  // At rtol = atol = 1e-8 over 10 s: Dopri5 ~1e-8; Cash-Karp ~1e-6, set by its cubic Hermite
  // dense output; BDF2 ~1e-5, whose global error grows as tol^(2/3) times the time span.
  const IntegratorMethod method = GetParam();
  const double accuracy =
      method == IntegratorMethod::Dopri5 ? 1e-7 : (method == IntegratorMethod::CashKarp ? 1e-5 : 1e-4);
  EXPECT_LT(outputError(r, oscillatorExact), accuracy);

  ASSERT_FALSE(r.stepTimes_s.empty());
  EXPECT_EQ(static_cast<long>(r.stepTimes_s.size()), r.stats.acceptedSteps);
  for (size_t i = 1; i < r.stepTimes_s.size(); ++i) EXPECT_LT(r.stepTimes_s[i - 1], r.stepTimes_s[i]);
  EXPECT_EQ(r.stepTimes_s.back(), times.back());
  // Steps are not clipped to output times: only the final one coincides with an output.
  int coinciding = 0;
  for (double t : r.stepTimes_s) coinciding += std::count(times.begin(), times.end(), t) > 0 ? 1 : 0;
  EXPECT_EQ(coinciding, 1);
  // Each output follows the onStep of the step that contains it.
  for (size_t i = 1; i < times.size(); ++i) {
    EXPECT_GE(r.lastStepBeforeOutput_s[i], times[i]);
    const auto step = std::find(r.stepTimes_s.begin(), r.stepTimes_s.end(), r.lastStepBeforeOutput_s[i]);
    if (step != r.stepTimes_s.begin()) {
      EXPECT_LT(*(step - 1), times[i]);
    }
  }
}

TEST_P(AdaptiveTest, StepsNeverExceedMaxStep) {
  IntegratorSettings s = adaptive(GetParam());
  s.maxStep_s = 0.03;
  const RunRecord r = run(oscillator(), s, 0.0, oscillatorExact(0.0), {3.0});
  double previous_s = 0.0;
  for (double t_s : r.stepTimes_s) {
    EXPECT_LE(t_s - previous_s, 0.03 * (1.0 + 1e-12)) << "step ending at " << t_s;
    previous_s = t_s;
  }
  EXPECT_GE(r.stats.acceptedSteps, 100);
}

TEST_P(AdaptiveTest, OutputCallbackCanStopTheRun) {
  auto integrator = makeIntegrator(oscillator(), adaptive(GetParam()));
  int outputs = 0;
  const double reached = integrator->integrate(0.0, oscillatorExact(0.0), grid(0.5, 20), {},
                                               [&](double t_s, std::span<const double>) {
                                                 ++outputs;
                                                 return t_s < 2.0;
                                               });
  EXPECT_EQ(reached, 2.0);
  EXPECT_EQ(outputs, 5);
}

TEST_P(AdaptiveTest, ErrorScalesWithTolerance) {
  // Error per step control: 5(4) pairs with local extrapolation take h ~ tol^(1/5) and
  // reach a global error ~ tol; BDF2 takes h ~ tol^(1/3) and reaches ~ tol^(2/3).
  const bool bdf = GetParam() == IntegratorMethod::Bdf2;
  const double exponent = bdf ? 2.0 / 3.0 : 1.0;
  std::vector<double> stepErrors, outputErrors;
  std::vector<long> steps;
  for (double tol : {1e-4, 1e-6, 1e-8, 1e-10}) {
    const RunRecord r = run(riccati(), adaptive(GetParam(), tol), 0.0, riccatiExact(0.0), grid(0.25, 40));
    const double stepError = maxError(r.stepTimes_s, r.stepStates, riccatiExact);
    stepErrors.push_back(stepError);
    outputErrors.push_back(outputError(r, riccatiExact));
    steps.push_back(r.stats.acceptedSteps);
    EXPECT_LT(stepError, 10.0 * std::pow(tol, exponent)) << "tol " << tol;
    EXPECT_GT(stepError, 0.1 * std::pow(tol, exponent)) << "tol " << tol;
  }
  const double expectedRatio = std::pow(100.0, exponent);  // per tol / 100
  for (size_t i = 0; i + 1 < stepErrors.size(); ++i) {
    const double ratio = stepErrors[i] / stepErrors[i + 1];
    EXPECT_GT(ratio, expectedRatio / 3.0) << stepErrors[i] << " -> " << stepErrors[i + 1];
    EXPECT_LT(ratio, expectedRatio * 3.0) << stepErrors[i] << " -> " << stepErrors[i + 1];
    // Dense output follows (Cash-Karp's cubic Hermite more slowly, as h^4 ~ tol^(4/5)).
    EXPECT_GT(outputErrors[i] / outputErrors[i + 1], 10.0)
        << outputErrors[i] << " -> " << outputErrors[i + 1];
    EXPECT_GT(steps[i + 1], steps[i]);
  }
}

TEST_P(AdaptiveTest, BlowUpThrowsStepSizeErrorNearTheSingularity) {
  // y' = y^2, y(0) = 1: y = 1 / (1 - t) is infinite at t = 1.
  OdeProblem problem;
  problem.dimension = 1;
  problem.rhs = [](double, std::span<const double> y, std::span<double> dydt) { dydt[0] = y[0] * y[0]; };
  const StepSizeError e = stepSizeErrorOf(problem, GetParam(), {1.0}, {0.0, 0.5, 2.0});
  // The explicit pairs may cross t = 1 by ~1e-6 s: their y ~ 1e12 there is still finite.
  EXPECT_NEAR(e.time_s, 1.0, 1e-3) << e.what();
  const std::string message = e.what();
  const size_t at = message.find("t = ");
  ASSERT_NE(at, std::string::npos) << message;
  EXPECT_NEAR(std::stod(message.substr(at + 4)), 1.0, 1e-3) << message;
}

TEST_P(AdaptiveTest, MaxStepsThrowsStepSizeError) {
  const StepSizeError e = stepSizeErrorOf(oscillator(), GetParam(), oscillatorExact(0.0), {1000.0}, 20);
  EXPECT_NE(std::string(e.what()).find("maxSteps = 20"), std::string::npos) << e.what();
  EXPECT_GT(e.time_s, 0.0);
}

TEST_P(AdaptiveTest, NonFiniteDerivativeIsRejectedUntilStepSizeError) {
  OdeProblem problem = oscillator();
  problem.rhs = [](double t_s, std::span<const double> y, std::span<double> dydt) {
    dydt[0] = y[1];
    dydt[1] = t_s > 0.5 ? std::nan("") : -y[0];
  };
  const StepSizeError e = stepSizeErrorOf(problem, GetParam(), oscillatorExact(0.0), {2.0});
  EXPECT_NEAR(e.time_s, 0.5, 1e-3) << e.what();
}

struct RhsFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

TEST_P(AdaptiveTest, ExceptionsFromRhsAndOnStepPropagate) {
  OdeProblem problem = oscillator();
  problem.rhs = [](double t_s, std::span<const double> y, std::span<double> dydt) {
    if (t_s > 0.5) throw RhsFailure("rhs failed");
    dydt[0] = y[1];
    dydt[1] = -y[0];
  };
  const IntegratorSettings s = adaptive(GetParam());
  auto integrator = makeIntegrator(problem, s);
  EXPECT_THROW(integrator->integrate(0.0, oscillatorExact(0.0), std::vector<double>{1.0}, {}, {}),
               RhsFailure);
  // An exception from onStep propagates too, and the integrator can run again afterwards.
  auto plain = makeIntegrator(oscillator(), s);
  EXPECT_THROW(plain->integrate(0.0, oscillatorExact(0.0), std::vector<double>{1.0},
                                [](double t_s, std::span<const double>) {
                                  if (t_s > 0.3) throw RhsFailure("stop");
                                },
                                {}),
               RhsFailure);
  EXPECT_NO_THROW(plain->integrate(0.0, oscillatorExact(0.0), std::vector<double>{1.0}, {}, {}));
  EXPECT_GT(plain->stats().acceptedSteps, 0);
}

INSTANTIATE_TEST_SUITE_P(Methods, AdaptiveTest,
                         ::testing::Values(IntegratorMethod::Dopri5, IntegratorMethod::CashKarp,
                                           IntegratorMethod::Bdf2),
                         [](const auto& p) { return methodName(p.param); });

TEST(Bdf2, RejectsFixedStepMode) {
  IntegratorSettings s = fixedStep(IntegratorMethod::Bdf2, 0.1);
  EXPECT_THROW(makeIntegrator(oscillator(), s), std::invalid_argument);
}

// ---- BDF2 on a stiff banded system ----

// y' = A y with A = (n+1)^2 tridiag(1, -2, 1) (heat equation, Dirichlet ends). Eigenvectors
// v_k[j] = sin(k j pi / (n+1)), eigenvalues -4 (n+1)^2 sin^2(k pi / (2 (n+1))): from y0 =
// v_1 + v_n, y(t) = e^{l_1 t} v_1 + e^{l_n t} v_n. The stiffness ratio is l_n / l_1 ~ 4100.
struct HeatEquation {
  int n = 100;
  double eigenvalue(int k) const {
    const double s = std::sin(k * std::numbers::pi / (2.0 * (n + 1)));
    return -4.0 * (n + 1) * (n + 1) * s * s;
  }
  double mode(int k, int j) const { return std::sin(k * (j + 1) * std::numbers::pi / (n + 1)); }
  std::vector<double> exact(double t_s) const {
    std::vector<double> y(n);
    for (int j = 0; j < n; ++j)
      y[j] = std::exp(eigenvalue(1) * t_s) * mode(1, j) + std::exp(eigenvalue(n) * t_s) * mode(n, j);
    return y;
  }
  OdeProblem problem(bool banded) const {
    OdeProblem p;
    p.dimension = n;
    p.lowerBandwidth = p.upperBandwidth = banded ? 1 : -1;
    const double scale = (n + 1.0) * (n + 1.0);
    const int size = n;
    p.rhs = [scale, size](double, std::span<const double> y, std::span<double> dydt) {
      for (int j = 0; j < size; ++j) {
        const double left = j > 0 ? y[j - 1] : 0.0, right = j + 1 < size ? y[j + 1] : 0.0;
        dydt[j] = scale * (left - 2.0 * y[j] + right);
      }
    };
    return p;
  }
};

TEST(Bdf2, StiffBandedSystemIsAccurateWithFarFewerStepsThanDopri5) {
  const HeatEquation heat;
  const auto times = grid(0.05, 20);  // 0 .. 1 s: the slow mode decays by e^-9.9
  IntegratorSettings s = adaptive(IntegratorMethod::Bdf2, 1e-6);
  const RunRecord banded = run(heat.problem(true), s, 0.0, heat.exact(0.0), times);
  const RunRecord dense = run(heat.problem(false), s, 0.0, heat.exact(0.0), times);
  s.method = IntegratorMethod::Dopri5;
  const RunRecord explicitRun = run(heat.problem(true), s, 0.0, heat.exact(0.0), times);

  EXPECT_TRUE(CvodeBdf(heat.problem(true), s).usesBandSolver());
  EXPECT_FALSE(CvodeBdf(heat.problem(false), s).usesBandSolver());
  auto exact = [&](double t_s) { return heat.exact(t_s); };
  const double bdfError = outputError(banded, exact), explicitError = outputError(explicitRun, exact);
  EXPECT_LT(bdfError, 1e-4);
  EXPECT_LT(explicitError, 1e-4);
  // Dopri5 sits at its stability limit (|h l_n| <= 3.3); BDF2 is A-stable.
  EXPECT_LT(10 * banded.stats.acceptedSteps, explicitRun.stats.acceptedSteps);
  const double stabilityLimitedSteps = times.back() * -heat.eigenvalue(heat.n) / 3.3;
  EXPECT_GT(explicitRun.stats.acceptedSteps, 0.8 * stabilityLimitedSteps);

  // The band path gives the dense path's answer, at a fraction of the Jacobian's RHS cost
  // (3 difference quotients per Jacobian instead of n).
  double pathDifference = 0.0;
  for (size_t i = 0; i < banded.outputs.size(); ++i)
    for (int j = 0; j < heat.n; ++j)
      pathDifference = std::max(pathDifference, std::abs(banded.outputs[i][j] - dense.outputs[i][j]));
  EXPECT_LT(pathDifference, 1e-7);
  EXPECT_GT(banded.stats.jacobianEvaluations, 0);
  EXPECT_LT(banded.stats.rhsEvaluations, dense.stats.rhsEvaluations);
  std::printf(
      "[ measured ] heat n=%d, tol 1e-6: BDF2 band %ld steps (%ld rejected, %ld RHS, %ld Jacobians, "
      "error %.1e), dense %ld steps (%ld RHS), band - dense %.1e; Dopri5 %ld steps (%ld RHS, error %.1e)\n",
      heat.n, banded.stats.acceptedSteps, banded.stats.rejectedSteps, banded.stats.rhsEvaluations,
      banded.stats.jacobianEvaluations, bdfError, dense.stats.acceptedSteps, dense.stats.rhsEvaluations,
      pathDifference, explicitRun.stats.acceptedSteps, explicitRun.stats.rhsEvaluations, explicitError);
}

TEST(MakeIntegrator, ChoosesTheMethod) {
  const std::pair<IntegratorMethod, const char*> expected[] = {
      {IntegratorMethod::Dopri5, "Dormand-Prince 5(4)"},
      {IntegratorMethod::CashKarp, "Cash-Karp 5(4)"},
      {IntegratorMethod::Bdf2, "CVODE BDF (order <= 2)"}};
  for (const auto& [method, name] : expected)
    EXPECT_STREQ(makeIntegrator(oscillator(), adaptive(method))->name(), name);
}

}  // namespace
}  // namespace buoysim::test
