#include "core/solver/generalized_alpha.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/solver/difference_jacobian.hpp"
#include "core/solver/kinematic_block_solver.hpp"
#include "core/solver/kinematic_matrix.hpp"

namespace buoysim {

namespace {

constexpr int kMaxNewtonIterations = 10;
constexpr int kMaxRefreshes = 3;          // new Newton matrices within one step
constexpr double kSlowContraction = 0.3;  // a correction shrinking slower than this asks for one
// Newton stops when its last correction is below this share of the tolerances (rtol, atol):
// well under the step's own error, so that the step, not the iteration, sets the accuracy.
constexpr double kNewtonTolerance = 1e-2;

bool allFinite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double x) { return std::isfinite(x); });
}

}  // namespace

// Vectors in the state's layout, blocks [q (k), v (k)]; the accelerations a live in the v
// slots of theirs (their q slots stay 0).
struct GeneralizedAlpha::Workspace {
  Workspace(int n, int blocks, int half, bool headReach, ErrorMeasure errorMeasure)
      : y(n), yNew(n), acceleration(n, 0.0), accelerationNew(n, 0.0), accelerationOld(n, 0.0), yStar(n), dydt(n), b(n, 0.0), delta(n),
        correction(n), yOut(n), jacobian(blocks, half, headReach),
        newton(blocks, half, headReach), factorisation(blocks, half, headReach),
        measure(std::move(errorMeasure)), k(half) {}
  std::vector<double> y, yNew, acceleration, accelerationNew, accelerationOld, yStar, dydt, b, delta, correction, yOut;
  double previousStep_s = 0.0;  // the last accepted step, whose start accelerationOld holds
  KinematicMatrix jacobian, newton;
  KinematicBlockFactorisation factorisation;
  double factoredStep_s = 0.0;  // the step the factored Newton matrix is for; 0 = none
  ErrorMeasure measure;
  int k;

  bool isV(std::size_t m) const { return static_cast<int>(m) % (2 * k) >= k; }
};

GeneralizedAlpha::GeneralizedAlpha(OdeProblem problem, IntegratorSettings settings)
    : problem_(std::move(problem)), settings_(settings) {
  const std::string prefix = std::string(name()) + ": ";
  if (problem_.dimension <= 0 || !problem_.rhs) throw std::invalid_argument(prefix + "the problem has no right-hand side");
  const int k = problem_.kinematicBlockSize;
  if (k < 1 || k > 3 || problem_.dimension % (2 * k) != 0)
    throw std::invalid_argument(prefix + "needs a second-order block chain (kinematicBlockSize 1 to 3)");
  if (!(settings_.fixedStep_s > 0.0) || !std::isfinite(settings_.fixedStep_s))
    throw std::invalid_argument(prefix + "needs a step fixedStep_s > 0");
  if (!(settings_.rhoInfinity >= 0.0 && settings_.rhoInfinity <= 1.0))
    throw std::invalid_argument(prefix + "needs 0 <= rhoInfinity <= 1");
  if (!(settings_.rtol >= 0.0) || !(settings_.atol >= 0.0) || settings_.rtol + settings_.atol <= 0.0)
    throw std::invalid_argument(prefix + "rtol and atol must be >= 0 and not both 0");
  const double rho = settings_.rhoInfinity;
  alphaM_ = (2.0 * rho - 1.0) / (rho + 1.0);
  alphaF_ = rho / (rho + 1.0);
  gamma_ = 0.5 - alphaM_ + alphaF_;
  beta_ = 0.25 * (1.0 - alphaM_ + alphaF_) * (1.0 - alphaM_ + alphaF_);
}

bool GeneralizedAlpha::attemptStep(Workspace& ws, double t_s, double h_s) {
  const auto n = ws.y.size();
  const double am = alphaM_, af = alphaF_;
  const double tStar_s = t_s + (1.0 - af) * h_s;
  // q_{n+1}, v_{n+1} from the accelerations (Newmark), and the state where f is taken.
  const auto update = [&] {
    for (std::size_t m = 0; m < n; m += 2 * ws.k) {
      for (int c = 0; c < ws.k; ++c) {
        const std::size_t q = m + c, v = m + ws.k + c;
        const double a0 = ws.acceleration[v], a1 = ws.accelerationNew[v];
        ws.yNew[q] = ws.y[q] + h_s * ws.y[v] + h_s * h_s * ((0.5 - beta_) * a0 + beta_ * a1);
        ws.yNew[v] = ws.y[v] + h_s * ((1.0 - gamma_) * a0 + gamma_ * a1);
      }
    }
    for (std::size_t m = 0; m < n; ++m) ws.yStar[m] = (1.0 - af) * ws.yNew[m] + af * ws.y[m];
  };
  // The prediction: the accelerations extrapolated linearly from the last two steps (held on
  // the first step and after a change of step).
  const bool extrapolate = ws.previousStep_s == h_s;
  for (std::size_t m = 0; m < n; ++m)
    ws.accelerationNew[m] = extrapolate ? 2.0 * ws.acceleration[m] - ws.accelerationOld[m] : ws.acceleration[m];
  update();
  if (!allFinite(ws.yStar)) return false;

  // Newton's matrix I - c_v df/dv - c_q df/dq in the kinematic solver's form: q rows [I, -c_v I],
  // v rows vv = I - c_v df/dv and vq = -(c_q / c_v) df/dq, whose reduced matrix vv + c_v vq it is.
  const double cv = (1.0 - af) * gamma_ * h_s / (1.0 - am);
  const double cq = (1.0 - af) * beta_ * h_s * h_s / (1.0 - am);
  const auto factorNewtonMatrix = [&]() -> bool {
    ws.jacobian.setZero();
    ws.jacobian.qv = 1.0;
    if (problem_.kinematicJacobian) {
      problem_.kinematicJacobian(tStar_s, ws.yStar, ws.jacobian);
    } else {
      problem_.rhs(tStar_s, ws.yStar, ws.dydt);
      ++stats_.rhsEvaluations;
      if (!differenceKinematicJacobian(problem_.rhs, tStar_s, ws.yStar, ws.dydt, ws.jacobian, ws.delta,
                                       ws.correction, &stats_.rhsEvaluations))
        return false;
    }
    ++stats_.jacobianEvaluations;
    const int k = ws.k, blocks = ws.jacobian.blocks();
    ws.newton.setZero();
    ws.newton.qq = 1.0;
    ws.newton.qv = -cv;
    for (int i = 0; i < blocks; ++i) {
      for (int o = 0; o < ws.jacobian.neighbours(i); ++o) {
        const double *jq = ws.jacobian.vq(i, o), *jv = ws.jacobian.vv(i, o);
        double *mq = ws.newton.vq(i, o), *mv = ws.newton.vv(i, o);
        for (int e = 0; e < k * k; ++e) {
          mv[e] = -cv * jv[e] + (o == 1 && e % (k + 1) == 0 ? 1.0 : 0.0);
          mq[e] = -(cq / cv) * jq[e];
        }
      }
    }
    return ws.factorisation.factor(ws.newton);
  };
  // Modified Newton on the matrix of an earlier step of the same size, as long as it serves;
  // it is formed again where the iteration stalls (a slack element gone taut, a node reaching
  // the bed since the matrix was formed).
  int refreshes = 0;
  if (ws.factoredStep_s != h_s) {
    ws.factoredStep_s = 0.0;
    if (!factorNewtonMatrix()) return false;
    ws.factoredStep_s = h_s;
    ++refreshes;
  }
  double previous = std::numeric_limits<double>::infinity();
  for (int iteration = 0; iteration < kMaxNewtonIterations; ++iteration) {
    problem_.rhs(tStar_s, ws.yStar, ws.dydt);
    ++stats_.rhsEvaluations;
    for (std::size_t m = 0; m < n; ++m)
      ws.b[m] = ws.isV(m) ? -((1.0 - am) * ws.accelerationNew[m] + am * ws.acceleration[m] - ws.dydt[m]) / (1.0 - am)
                          : 0.0;
    ws.factorisation.solve(ws.b.data(), ws.delta.data());
    ++stats_.linearSolves;
    for (std::size_t m = 0; m < n; m += 2 * ws.k) {
      for (int c = 0; c < ws.k; ++c) {
        const double da = ws.delta[m + ws.k + c];
        ws.accelerationNew[m + ws.k + c] += da;
        ws.correction[m + c] = beta_ * h_s * h_s * da;  // what it moves q_{n+1} and v_{n+1} by
        ws.correction[m + ws.k + c] = gamma_ * h_s * da;
      }
    }
    update();
    if (!allFinite(ws.yStar)) return false;
    // Converged when the error left, estimated from the contraction rate r as size r / (1 - r)
    // (CVODE's test), is below the tolerance: a small correction of a slow iteration is not enough.
    const double size = ws.measure.norm(ws.correction.data(), ws.yNew.data());
    const double rate = iteration > 0 ? size / previous : 0.0;
    const double remaining = iteration > 0 ? (rate < 1.0 ? size * rate / (1.0 - rate) : size * 1e3) : size;
    if (remaining <= kNewtonTolerance && size <= 10.0 * kNewtonTolerance) return true;
    if (size > kSlowContraction * previous && refreshes < kMaxRefreshes) {
      ++refreshes;
      ws.factoredStep_s = 0.0;
      if (!factorNewtonMatrix()) return false;
      ws.factoredStep_s = h_s;
    }
    previous = size;
  }
  ws.factoredStep_s = 0.0;  // a failed step starts its half steps on fresh matrices
  return false;
}

double GeneralizedAlpha::integrate(double t0_s, std::span<const double> y0, std::span<const double> outputTimes_s,
                                   const StepCallback& onStep, const OutputCallback& onOutput) {
  const std::string prefix = std::string(name()) + ": ";
  const int n = problem_.dimension;
  checkIntegrateArguments(prefix, n, t0_s, y0, outputTimes_s);
  stats_ = IntegratorStats{};
  if (outputTimes_s.empty()) return t0_s;
  const std::optional<size_t> firstPending = reportOutputsAtStart(t0_s, y0, outputTimes_s, onOutput);
  if (!firstPending || *firstPending == outputTimes_s.size()) return t0_s;
  size_t next = *firstPending;
  const double tEnd_s = outputTimes_s.back();

  const int k = problem_.kinematicBlockSize;
  Workspace ws(n, n / (2 * k), k, problem_.kinematicHeadReach, ErrorMeasure(problem_.errorGroupOf, n, settings_.rtol, settings_.atol));
  std::copy(y0.begin(), y0.end(), ws.y.begin());
  problem_.rhs(t0_s, ws.y, ws.dydt);  // a_0 = f(t_0, q_0, v_0)
  ++stats_.rhsEvaluations;
  for (int m = 0; m < n; ++m) ws.acceleration[m] = ws.isV(m) ? ws.dydt[m] : 0.0;

  double t_s = t0_s;
  while (t_s < tEnd_s) {
    if (stats_.acceptedSteps + stats_.rejectedSteps >= settings_.maxSteps)
      throw StepSizeError(prefix + fmt::format("more than maxSteps = {} steps needed; stopped at t = {} s",
                                               settings_.maxSteps, t_s),
                          t_s);
    // Steps of fixedStep_s; the last ends at the last output time (a sliver joins it).
    double h_s = settings_.fixedStep_s;
    const bool last = t_s + h_s >= tEnd_s - 1e-10 * h_s;
    if (last) h_s = tEnd_s - t_s;
    while (!attemptStep(ws, t_s, h_s)) {
      ++stats_.rejectedSteps;
      ++stats_.nonlinearSolveFailures;
      ++stats_.newtonConvergenceFailures;
      h_s *= 0.5;
      if (h_s < settings_.minStep_s || t_s + h_s == t_s)
        throw StepSizeError(prefix + fmt::format("Newton's iteration did not converge at t = {} s even with a step "
                                                 "of {} s (the minimum is {} s)",
                                                 t_s, 2.0 * h_s, settings_.minStep_s),
                            t_s);
    }
    ++stats_.acceptedSteps;
    stats_.lastStep_s = h_s;
    const double t1_s = last && h_s == tEnd_s - t_s ? tEnd_s : t_s + h_s;
    if (onStep) onStep(t1_s, ws.yNew);
    // Outputs in (t_s, t1_s]: cubic Hermite, q with its velocities, v with the accelerations.
    for (; next < outputTimes_s.size() && outputTimes_s[next] <= t1_s; ++next) {
      const double theta = (outputTimes_s[next] - t_s) / h_s;
      const double h00 = (1.0 + 2.0 * theta) * (1.0 - theta) * (1.0 - theta), h10 = theta * (1.0 - theta) * (1.0 - theta);
      const double h01 = theta * theta * (3.0 - 2.0 * theta), h11 = theta * theta * (theta - 1.0);
      for (int m = 0; m < n; m += 2 * k) {
        for (int c = 0; c < k; ++c) {
          const int q = m + c, v = m + k + c;
          ws.yOut[q] = h00 * ws.y[q] + h10 * h_s * ws.y[v] + h01 * ws.yNew[q] + h11 * h_s * ws.yNew[v];
          ws.yOut[v] = h00 * ws.y[v] + h10 * h_s * ws.acceleration[v] + h01 * ws.yNew[v] +
                       h11 * h_s * ws.accelerationNew[v];
        }
      }
      if (!onOutput(outputTimes_s[next], ws.yOut)) return outputTimes_s[next];
    }
    std::swap(ws.y, ws.yNew);
    std::swap(ws.accelerationOld, ws.acceleration);
    std::swap(ws.acceleration, ws.accelerationNew);
    ws.previousStep_s = h_s;
    t_s = t1_s;
  }
  return tEnd_s;
}

}  // namespace buoysim
