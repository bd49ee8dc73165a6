// The explicit Runge-Kutta pairs (Dormand-Prince and Cash-Karp 5(4)): tableau order
// conditions, convergence order of the step and of the dense output at fixed steps, and a
// step loop that allocates nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>
#include <tuple>
#include <vector>

#include "core/solver/explicit_rk.hpp"
#include "core/solver/ode.hpp"
#include "integrator_harness.hpp"

// Counts global allocations, to show that the step loop allocates nothing. The replaced
// operators (the nothrow forms too, which the kinematic block solver uses: a sanitizer's own
// nothrow new would otherwise meet this free) pair malloc with free; noinline keeps them whole so that tools which replace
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
[[gnu::noinline]] void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  ++gAllocations;
  return std::malloc(size == 0 ? 1 : size);
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace buoysim::test {
namespace {

struct TestProblem {
  const char* name;
  OdeProblem (*make)();
  std::vector<double> (*exact)(double);
};
const TestProblem kProblems[] = {{"oscillator", oscillator, oscillatorExact},
                                 {"riccati", riccati, riccatiExact}};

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

}  // namespace
}  // namespace buoysim::test
