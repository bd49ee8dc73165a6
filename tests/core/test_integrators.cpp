// The generic ODE integrators on problems with known solutions: tableau order conditions,
// convergence order of the step and of the dense output, exact output times, error against
// tolerance, BDF2 on a stiff banded system, failures and exceptions.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/cvode_bdf.hpp"
#include "core/explicit_rk.hpp"
#include "core/ode.hpp"

// Counts global allocations, to show that the step loop allocates nothing. The replaced
// operators pair malloc with free; noinline keeps them whole so that tools which replace
// them again (valgrind) see matching pairs, and GCC's pairing check cannot see through them.
namespace {
std::atomic<long> gAllocations{0};
}
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
[[gnu::noinline]] void* operator new(std::size_t size) {
  ++gAllocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace buoysim {
namespace {

// q' = p, p' = -q (y'' = -y): q = sin t, p = cos t.
OdeProblem oscillator() {
  OdeProblem problem;
  problem.dimension = 2;
  problem.rhs = [](double, std::span<const double> y, std::span<double> dydt) {
    dydt[0] = y[1];
    dydt[1] = -y[0];
  };
  return problem;
}
std::vector<double> oscillatorExact(double t_s) { return {std::sin(t_s), std::cos(t_s)}; }

// y' = -2 t y^2, y(0) = 1: y = 1 / (1 + t^2). Nonlinear and non-autonomous, so that the
// order conditions of the nonlinear trees are exercised, not only those of linear problems.
OdeProblem riccati() {
  OdeProblem problem;
  problem.dimension = 1;
  problem.rhs = [](double t_s, std::span<const double> y, std::span<double> dydt) {
    dydt[0] = -2.0 * t_s * y[0] * y[0];
  };
  return problem;
}
std::vector<double> riccatiExact(double t_s) { return {1.0 / (1.0 + t_s * t_s)}; }

struct TestProblem {
  const char* name;
  OdeProblem (*make)();
  std::vector<double> (*exact)(double);
};
const TestProblem kProblems[] = {{"oscillator", oscillator, oscillatorExact},
                                 {"riccati", riccati, riccatiExact}};

struct RunRecord {
  std::vector<double> outputTimes_s, stepTimes_s;
  std::vector<std::vector<double>> outputs, stepStates;
  std::vector<double> lastStepBeforeOutput_s;  // the latest onStep time when each output came
  IntegratorStats stats;
  double returned_s = 0.0;
};

RunRecord run(const OdeProblem& problem, const IntegratorSettings& settings, double t0_s,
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
template <typename Exact>
double outputError(const RunRecord& r, Exact exact) {
  return maxError(r.outputTimes_s, r.outputs, exact);
}

std::string methodName(IntegratorMethod method) {
  return method == IntegratorMethod::Dopri5     ? "Dopri5"
         : method == IntegratorMethod::CashKarp ? "CashKarp"
                                                : "Bdf2";
}

IntegratorSettings adaptive(IntegratorMethod method, double tol = 1e-6) {
  IntegratorSettings s;
  s.method = method;
  s.rtol = s.atol = tol;
  return s;
}

IntegratorSettings fixedStep(IntegratorMethod method, double h_s) {
  IntegratorSettings s;
  s.method = method;
  s.adaptive = false;
  s.initialStep_s = h_s;
  return s;
}

// ---- Tableaux: order conditions of all rooted trees up to order 5 (Butcher) ----

struct Tree {
  std::vector<double> phi;  // elementary weight per stage
  int order;
  double inverseGamma;  // 1 / gamma(tree)
};

// Trees for an s-stage tableau; for a pair that is not FSAL the dense output has one more
// "stage", f(t1, y1), i.e. c = 1 and a = b, appended here.
std::vector<Tree> trees(const ButcherTableau& t, bool withEndStage) {
  const int s = withEndStage ? t.stages + 1 : t.stages;
  auto a = [&](int i, int j) { return (withEndStage && i == t.stages) ? t.b[j] : t.a[i][j]; };
  auto c = [&](int i) { return (withEndStage && i == t.stages) ? 1.0 : t.c[i]; };
  auto A = [&](const std::vector<double>& v) {
    std::vector<double> r(s, 0.0);
    for (int i = 0; i < s; ++i)
      for (int j = 0; j < i; ++j) r[i] += a(i, j) * v[j];
    return r;
  };
  auto mul = [&](const std::vector<double>& u, const std::vector<double>& v) {
    std::vector<double> r(s);
    for (int i = 0; i < s; ++i) r[i] = u[i] * v[i];
    return r;
  };
  std::vector<double> one(s, 1.0), cv(s);
  for (int i = 0; i < s; ++i) cv[i] = c(i);
  const auto c2 = mul(cv, cv), c3 = mul(c2, cv), c4 = mul(c3, cv);
  const auto Ac = A(cv), Ac2 = A(c2), Ac3 = A(c3), AAc = A(Ac), cAc = mul(cv, Ac);
  // clang-format off
  return {{one, 1, 1.0},          {cv, 2, 1.0 / 2},        {c2, 3, 1.0 / 3},
          {Ac, 3, 1.0 / 6},       {c3, 4, 1.0 / 4},        {cAc, 4, 1.0 / 8},
          {Ac2, 4, 1.0 / 12},     {AAc, 4, 1.0 / 24},      {c4, 5, 1.0 / 5},
          {mul(c2, Ac), 5, 1.0 / 10}, {mul(cv, Ac2), 5, 1.0 / 15}, {mul(cv, AAc), 5, 1.0 / 30},
          {mul(Ac, Ac), 5, 1.0 / 20}, {Ac3, 5, 1.0 / 20},   {A(cAc), 5, 1.0 / 40},
          {A(Ac2), 5, 1.0 / 60},  {A(AAc), 5, 1.0 / 120}};
  // clang-format on
}

// Largest defect of sum_i w_i phi_i = scale^order / gamma over the trees of each order.
std::vector<double> defects(const std::vector<Tree>& ts, const std::vector<double>& w, double scale = 1.0) {
  std::vector<double> worst(6, 0.0);
  for (const auto& tree : ts) {
    double sum = 0.0;
    for (size_t i = 0; i < w.size(); ++i) sum += w[i] * tree.phi[i];
    worst[tree.order] =
        std::max(worst[tree.order], std::abs(sum - std::pow(scale, tree.order) * tree.inverseGamma));
  }
  return worst;
}

std::vector<double> denseWeights(const ButcherTableau& t, double theta) {
  std::vector<double> w(t.denseTerms(), 0.0);
  for (int i = 0; i < t.denseTerms(); ++i)
    for (int m = 0; m < kMaxDenseDegree; ++m) w[i] += t.dense[i][m] * std::pow(theta, m + 1);
  return w;
}

class TableauTest : public ::testing::TestWithParam<const ButcherTableau* (*)()> {};

TEST_P(TableauTest, SatisfiesOrderConditionsOfSolutionEstimateAndDenseOutput) {
  const ButcherTableau& t = *GetParam()();
  for (int i = 0; i < t.stages; ++i) {
    double rowSum = 0.0;
    for (int j = 0; j < i; ++j) rowSum += t.a[i][j];
    EXPECT_NEAR(rowSum, t.c[i], 1e-15) << t.name << " row " << i;
  }
  const auto ts = trees(t, false);
  const std::vector<double> b(t.b.begin(), t.b.begin() + t.stages),
      bHat(t.bHat.begin(), t.bHat.begin() + t.stages);
  const auto dB = defects(ts, b), dHat = defects(ts, bHat);
  for (int p = 1; p <= t.order; ++p) EXPECT_LT(dB[p], 1e-15) << t.name << " b, order " << p;
  for (int p = 1; p <= t.embeddedOrder; ++p) EXPECT_LT(dHat[p], 1e-15) << t.name << " bHat, order " << p;
  EXPECT_GT(dHat[t.embeddedOrder + 1], 1e-4)
      << t.name << ": bHat must be of lower order to estimate the error";

  const auto tsDense = trees(t, !t.firstSameAsLast);
  for (double theta : {0.2, 0.5, 0.77, 1.0}) {
    const auto d = defects(tsDense, denseWeights(t, theta), theta);
    for (int p = 1; p <= t.denseOrder; ++p)
      EXPECT_LT(d[p], 1e-14) << t.name << " theta " << theta << " order " << p;
  }
  const auto atOne = denseWeights(t, 1.0);  // the dense output ends on y1
  for (int i = 0; i < t.stages; ++i) EXPECT_NEAR(atOne[i], t.b[i], 1e-14) << t.name << " stage " << i;
  // C1: the interpolant's slope is f(t0, y0) at theta = 0 and f(t1, y1) at theta = 1.
  for (int i = 0; i < t.denseTerms(); ++i) {
    double slopeAtOne = 0.0;
    for (int m = 0; m < kMaxDenseDegree; ++m) slopeAtOne += (m + 1) * t.dense[i][m];
    EXPECT_NEAR(t.dense[i][0], i == 0 ? 1.0 : 0.0, 1e-14) << t.name << " slot " << i;
    EXPECT_NEAR(slopeAtOne, i == t.endDerivativeSlot() ? 1.0 : 0.0, 1e-13) << t.name << " slot " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Pairs, TableauTest,
                         ::testing::Values([] { return &dormandPrince54(); }, [] { return &cashKarp54(); }),
                         [](const auto& p) { return p.index == 0 ? "DormandPrince" : "CashKarp"; });

// ---- Convergence order (fixed steps, through the production step code) ----

class ExplicitOrderTest : public ::testing::TestWithParam<std::tuple<IntegratorMethod, int>> {};

// log2 of the error ratio per halving of the step must lie in [low, high].
void expectOrders(const std::vector<double>& errors, double low, double high, const char* label) {
  for (size_t i = 0; i + 1 < errors.size(); ++i) {
    const double order = std::log2(errors[i] / errors[i + 1]);
    EXPECT_GT(order, low) << label << " errors " << errors[i] << " -> " << errors[i + 1];
    EXPECT_LT(order, high) << label << " errors " << errors[i] << " -> " << errors[i + 1];
  }
}

TEST_P(ExplicitOrderTest, StepErrorIsFifthOrder) {
  const auto [method, problemIndex] = GetParam();
  const TestProblem& p = kProblems[problemIndex];
  const double tEnd_s = 2.0;
  std::vector<double> errors;
  // From 40 steps on the Riccati problem is in the asymptotic range (10 -> 20 falls 44x).
  for (int steps : {40, 80, 160}) {
    const RunRecord r = run(p.make(), fixedStep(method, tEnd_s / steps), 0.0, p.exact(0.0), {tEnd_s});
    EXPECT_EQ(r.stats.acceptedSteps, steps);
    EXPECT_EQ(r.stats.rejectedSteps, 0);
    errors.push_back(maxError(r.stepTimes_s, r.stepStates, p.exact));
  }
  expectOrders(errors, 4.7, 5.4, p.name);
}

TEST_P(ExplicitOrderTest, DenseOutputInsideStepsConvergesAtLeastAtFourthOrder) {
  const auto [method, problemIndex] = GetParam();
  const TestProblem& p = kProblems[problemIndex];
  const double tEnd_s = 2.0;
  std::vector<double> errors;
  for (int steps : {10, 20, 40, 80}) {
    const double h_s = tEnd_s / steps;
    std::vector<double> outputs;
    for (int i = 0; i < steps; ++i)
      for (double theta : {0.3, 0.65}) outputs.push_back((i + theta) * h_s);
    outputs.push_back(tEnd_s);
    const RunRecord r = run(p.make(), fixedStep(method, h_s), 0.0, p.exact(0.0), outputs);
    ASSERT_EQ(r.outputs.size(), outputs.size());
    std::vector<bool> atStepEnd(outputs.size(), false);
    atStepEnd.back() = true;
    errors.push_back(maxError(r.outputTimes_s, r.outputs, p.exact, atStepEnd));
  }
  // Local dense error: O(h^5) for the Dormand-Prince continuous extension (order 4),
  // O(h^4) for the cubic Hermite used with Cash-Karp; either falls >= ~16x per halving.
  const double expected = method == IntegratorMethod::Dopri5 ? 5.0 : 4.0;
  expectOrders(errors, expected - 0.4, expected + 0.6, p.name);
}

INSTANTIATE_TEST_SUITE_P(Methods, ExplicitOrderTest,
                         ::testing::Combine(::testing::Values(IntegratorMethod::Dopri5,
                                                              IntegratorMethod::CashKarp),
                                            ::testing::Values(0, 1)),
                         [](const auto& p) {
                           return methodName(std::get<0>(p.param)) + "_" +
                                  kProblems[std::get<1>(p.param)].name;
                         });

// ---- Adaptive runs, all three methods ----

class AdaptiveTest : public ::testing::TestWithParam<IntegratorMethod> {};

std::vector<double> grid(double dt_s, int count) {
  std::vector<double> times;
  for (int k = 0; k <= count; ++k) times.push_back(k * dt_s);
  return times;
}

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

TEST(ExplicitRungeKutta, StepLoopDoesNotAllocate) {
  // Allocation count of a whole run must not depend on the number of steps.
  auto allocationsFor = [](int steps) {
    auto integrator = makeIntegrator(oscillator(), fixedStep(IntegratorMethod::Dopri5, 10.0 / steps));
    const std::vector<double> y0 = oscillatorExact(0.0), times = grid(1.0, 10);
    const long before = gAllocations.load();
    integrator->integrate(
        0.0, y0, times, [](double, std::span<const double>) {},
        [](double, std::span<const double>) { return true; });
    return gAllocations.load() - before;
  };
  EXPECT_EQ(allocationsFor(100), allocationsFor(2000));
}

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
}  // namespace buoysim
