#include "core/solver/explicit_rk.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace buoysim {

namespace {

ButcherTableau makeDormandPrince54() {
  ButcherTableau t;
  t.name = "Dormand-Prince 5(4)";
  t.stages = 7;
  t.order = 5;
  t.embeddedOrder = 4;
  t.denseOrder = 4;
  t.firstSameAsLast = true;
  t.c = {0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0};
  t.a[1] = {1.0 / 5.0};
  t.a[2] = {3.0 / 40.0, 9.0 / 40.0};
  t.a[3] = {44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0};
  t.a[4] = {19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0};
  t.a[5] = {9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0};
  t.a[6] = {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0};
  t.b = {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0, 0.0};
  t.bHat = {5179.0 / 57600.0, 0.0,       7571.0 / 16695.0, 393.0 / 640.0, -92097.0 / 339200.0,
            187.0 / 2100.0,   1.0 / 40.0};
  // HNW II.6: b_i(theta) = theta^2 (3 - 2 theta) b_i + theta (theta - 1)^2 [i = 0]
  //   + theta^2 (theta - 1) [i = 6] + theta^2 (theta - 1)^2 * (a linear factor per stage),
  // expanded here in powers theta^1 .. theta^5 (exact rationals).
  t.dense[0] = {1.0, -4034104133.0 / 1410260304.0, 105330401.0 / 33982176.0, -13107642775.0 / 11282082432.0,
                6542295.0 / 470086768.0};
  t.dense[2] = {0.0, 132343189600.0 / 32700410799.0, -833316000.0 / 131326951.0,
                91412856700.0 / 32700410799.0, -523383600.0 / 10900136933.0};
  t.dense[3] = {0.0, -115792950.0 / 29380423.0, 185270875.0 / 16991088.0, -12653452475.0 / 1880347072.0,
                98134425.0 / 235043384.0};
  t.dense[4] = {0.0, 70805911779.0 / 24914598704.0, -4531260609.0 / 600351776.0,
                988140236175.0 / 199316789632.0, -14307999165.0 / 24914598704.0};
  t.dense[5] = {0.0, -331320693.0 / 205662961.0, 31361737.0 / 7433601.0, -2426908385.0 / 822651844.0,
                97305120.0 / 205662961.0};
  t.dense[6] = {0.0, 44764047.0 / 29380423.0, -1532549.0 / 353981.0, 90730570.0 / 29380423.0,
                -8293050.0 / 29380423.0};
  return t;
}

ButcherTableau makeCashKarp54() {
  ButcherTableau t;
  t.name = "Cash-Karp 5(4)";
  t.stages = 6;
  t.order = 5;
  t.embeddedOrder = 4;
  t.denseOrder = 3;
  t.firstSameAsLast = false;
  t.c = {0.0, 1.0 / 5.0, 3.0 / 10.0, 3.0 / 5.0, 1.0, 7.0 / 8.0};
  t.a[1] = {1.0 / 5.0};
  t.a[2] = {3.0 / 40.0, 9.0 / 40.0};
  t.a[3] = {3.0 / 10.0, -9.0 / 10.0, 6.0 / 5.0};
  t.a[4] = {-11.0 / 54.0, 5.0 / 2.0, -70.0 / 27.0, 35.0 / 27.0};
  t.a[5] = {1631.0 / 55296.0, 175.0 / 512.0, 575.0 / 13824.0, 44275.0 / 110592.0, 253.0 / 4096.0};
  t.b = {37.0 / 378.0, 0.0, 250.0 / 621.0, 125.0 / 594.0, 0.0, 512.0 / 1771.0};
  t.bHat = {2825.0 / 27648.0, 0.0, 18575.0 / 48384.0, 13525.0 / 55296.0, 277.0 / 14336.0, 1.0 / 4.0};
  // Cubic Hermite on [t0, t1] in the form y0 + h sum_i beta_i(theta) k_i, using
  // y1 - y0 = h sum_i b_i k_i: beta_i = h01(theta) b_i + h10(theta) [i = 0] + h11(theta) [i = s]
  // with h01 = 3 theta^2 - 2 theta^3, h10 = theta - 2 theta^2 + theta^3, h11 = theta^3 - theta^2.
  for (int i = 0; i < t.stages; ++i) t.dense[i] = {0.0, 3.0 * t.b[i], -2.0 * t.b[i], 0.0, 0.0};
  t.dense[0][0] += 1.0;
  t.dense[0][1] += -2.0;
  t.dense[0][2] += 1.0;
  t.dense[t.stages] = {0.0, -1.0, 1.0, 0.0, 0.0};
  return t;
}

bool allFinite(const double* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

std::string formatNumber(double value) {
  std::ostringstream out;
  out << std::setprecision(10) << value;
  return out.str();
}

}  // namespace

const ButcherTableau& dormandPrince54() {
  static const ButcherTableau tableau = makeDormandPrince54();
  return tableau;
}

const ButcherTableau& cashKarp54() {
  static const ButcherTableau tableau = makeCashKarp54();
  return tableau;
}

StepControllerDef dormandPrinceController() {
  StepControllerDef c;
  c.safety = 0.9;
  c.beta = 0.04;
  c.alpha = 0.2 - 0.75 * c.beta;
  c.shrinkExponent = 0.2;
  c.minGrowth = 0.2;
  c.maxGrowth = 10.0;
  c.maxShrink = 0.2;
  return c;
}

StepControllerDef cashKarpController() {
  StepControllerDef c;
  c.safety = 0.9;
  c.beta = 0.0;
  c.alpha = 0.2;
  c.shrinkExponent = 0.25;
  c.minGrowth = 0.2;
  c.maxGrowth = 5.0;
  c.maxShrink = 0.1;
  return c;
}

// All per-run arrays, allocated once per integrate(): the RHS runs millions of times.
struct ExplicitRungeKutta::Workspace {
  Workspace(int n, int slots, ErrorMeasure errorMeasure)
      : storage(static_cast<size_t>(n) * (slots + 5)), measure(std::move(errorMeasure)) {
    for (int i = 0; i < slots; ++i) k[i] = storage.data() + static_cast<size_t>(n) * i;
    y = storage.data() + static_cast<size_t>(n) * slots;
    yNew = y + n;
    yStage = yNew + n;
    yOut = yStage + n;
    error = yOut + n;
  }
  std::vector<double> storage;
  ErrorMeasure measure;
  std::array<double*, kMaxRkStages + 1> k{};  // stage derivatives; pointers rotate between steps
  double* y = nullptr;                        // state at the step's start
  double* yNew = nullptr;                     // state at its end
  double* yStage = nullptr;                   // stage input (also the initial-step probe)
  double* yOut = nullptr;                     // dense output
  double* error = nullptr;                    // local error estimate (and other measured vectors)
};

ExplicitRungeKutta::ExplicitRungeKutta(OdeProblem problem, IntegratorSettings settings,
                                       const ButcherTableau& tableau, const StepControllerDef& controller)
    : problem_(std::move(problem)), settings_(settings), tableau_(tableau), controller_(controller) {
  const std::string prefix = std::string(tableau_.name) + ": ";
  if (problem_.dimension <= 0) throw std::invalid_argument(prefix + "the problem dimension must be positive");
  if (!problem_.rhs) throw std::invalid_argument(prefix + "the problem has no right-hand side");
  if (tableau_.stages < 2 || tableau_.stages > kMaxRkStages)
    throw std::invalid_argument(prefix + "unsupported number of stages");
  if (!(settings_.rtol >= 0.0) || !(settings_.atol >= 0.0) || settings_.rtol + settings_.atol <= 0.0)
    throw std::invalid_argument(prefix + "rtol and atol must be >= 0 and not both 0");
  if (!(settings_.minStep_s >= 0.0) || !(settings_.maxStep_s >= 0.0) || !(settings_.initialStep_s >= 0.0))
    throw std::invalid_argument(prefix + "initialStep_s, minStep_s and maxStep_s must be >= 0");
  if (!settings_.adaptive && !(settings_.initialStep_s > 0.0))
    throw std::invalid_argument(prefix + "fixed-step mode (adaptive = false) needs initialStep_s > 0");
  if (settings_.maxSteps <= 0) throw std::invalid_argument(prefix + "maxSteps must be positive");
}

void ExplicitRungeKutta::rhs(double t_s, const double* y, double* dydt) {
  const auto n = static_cast<size_t>(problem_.dimension);
  problem_.rhs(t_s, std::span<const double>(y, n), std::span<double>(dydt, n));
  ++stats_.rhsEvaluations;
}

double ExplicitRungeKutta::attemptStep(Workspace& ws, double t_s, double h_s) {
  const int n = problem_.dimension;
  const int s = tableau_.stages;
  for (int i = 1; i < s; ++i) {
    // An FSAL pair's last stage is evaluated at y1 itself (a[s-1] = b): it goes to yNew.
    const bool lastFsalStage = tableau_.firstSameAsLast && i == s - 1;
    const auto& ai = lastFsalStage ? tableau_.b : tableau_.a[i];
    double* input = lastFsalStage ? ws.yNew : ws.yStage;
    std::copy(ws.y, ws.y + n, input);
    for (int j = 0; j < i; ++j) {
      const double w = h_s * ai[j];
      if (w == 0.0) continue;
      const double* kj = ws.k[j];
      for (int m = 0; m < n; ++m) input[m] += w * kj[m];
    }
    // The RHS may throw for non-finite input; such a step is rejected instead.
    if (!allFinite(input, n)) return std::numeric_limits<double>::infinity();
    rhs(t_s + tableau_.c[i] * h_s, input, ws.k[i]);
  }
  if (!tableau_.firstSameAsLast) {
    std::copy(ws.y, ws.y + n, ws.yNew);
    for (int j = 0; j < s; ++j) {
      const double w = h_s * tableau_.b[j];
      if (w == 0.0) continue;
      const double* kj = ws.k[j];
      for (int m = 0; m < n; ++m) ws.yNew[m] += w * kj[m];
    }
  }
  // Scaled RMS norm of the local error estimate h sum (b - bHat) k (HNW II.4).
  std::array<double, kMaxRkStages> e{};
  for (int j = 0; j < s; ++j) e[j] = h_s * (tableau_.b[j] - tableau_.bHat[j]);
  for (int m = 0; m < n; ++m) {
    double err = 0.0;
    for (int j = 0; j < s; ++j)
      if (e[j] != 0.0) err += e[j] * ws.k[j][m];
    ws.error[m] = err;
  }
  return ws.measure.norm(ws.error, ws.y, ws.yNew);
}

void ExplicitRungeKutta::evaluateDense(const Workspace& ws, double h_s, double theta, double* yOut) const {
  const int n = problem_.dimension;
  const int terms = tableau_.denseTerms();
  std::array<double, kMaxRkStages + 1> weight{};
  for (int i = 0; i < terms; ++i) {
    double p = 0.0;  // Horner in theta, then one more factor theta (the series starts at theta^1)
    for (int m = kMaxDenseDegree - 1; m >= 0; --m) p = p * theta + tableau_.dense[i][m];
    weight[i] = h_s * p * theta;
  }
  std::copy(ws.y, ws.y + n, yOut);
  for (int i = 0; i < terms; ++i) {
    if (weight[i] == 0.0) continue;
    const double* ki = ws.k[i];
    for (int m = 0; m < n; ++m) yOut[m] += weight[i] * ki[m];
  }
}

// Starting step of HNW II.4 ("Starting step size"): from the sizes of y0, f(t0, y0) and an
// estimate of the second derivative from one explicit Euler probe.
double ExplicitRungeKutta::initialStep(Workspace& ws, double t0_s, double tEnd_s) {
  const int n = problem_.dimension;
  auto scaledNorm = [&](auto value) {
    for (int m = 0; m < n; ++m) ws.error[m] = value(m);
    return ws.measure.norm(ws.error, ws.y);
  };
  const double* f0 = ws.k[0];
  const double d0 = scaledNorm([&](int m) { return ws.y[m]; });
  const double d1 = scaledNorm([&](int m) { return f0[m]; });
  double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  const double span_s = tEnd_s - t0_s;
  h0 = std::min(h0, span_s);
  if (settings_.maxStep_s > 0.0) h0 = std::min(h0, settings_.maxStep_s);
  double* f1 = ws.k[1];  // free until the first stage evaluation
  for (int m = 0; m < n; ++m) ws.yStage[m] = ws.y[m] + h0 * f0[m];
  double d2 = std::numeric_limits<double>::infinity();
  if (allFinite(ws.yStage, n)) {
    rhs(t0_s + h0, ws.yStage, f1);
    d2 = scaledNorm([&](int m) { return f1[m] - f0[m]; }) / h0;
  }
  double h1 = 0.0;
  if (!std::isfinite(d2)) {
    h1 = 0.01 * h0;
  } else {
    const double dMax = std::max(d1, d2);
    const double q = std::min(tableau_.order, tableau_.embeddedOrder);
    h1 = dMax <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dMax, 1.0 / (q + 1.0));
  }
  double h = std::min(100.0 * h0, h1);
  if (settings_.maxStep_s > 0.0) h = std::min(h, settings_.maxStep_s);
  return std::min(h, span_s);
}

double ExplicitRungeKutta::integrate(double t0_s, std::span<const double> y0,
                                     std::span<const double> outputTimes_s, const StepCallback& onStep,
                                     const OutputCallback& onOutput) {
  const std::string prefix = std::string(tableau_.name) + ": ";
  const int n = problem_.dimension;
  checkIntegrateArguments(prefix, problem_.dimension, t0_s, y0, outputTimes_s);
  stats_ = IntegratorStats{};
  if (outputTimes_s.empty()) return t0_s;

  const auto un = static_cast<size_t>(n);
  const std::optional<size_t> firstPending = reportOutputsAtStart(t0_s, y0, outputTimes_s, onOutput);
  if (!firstPending || *firstPending == outputTimes_s.size()) return t0_s;
  size_t next = *firstPending;  // the first output not yet reported
  const double tEnd_s = outputTimes_s.back();

  Workspace ws(n, tableau_.denseTerms(), ErrorMeasure(problem_.errorGroupOf, n, settings_.rtol, settings_.atol));
  std::copy(y0.begin(), y0.end(), ws.y);
  rhs(t0_s, ws.y, ws.k[0]);

  double h_s = settings_.initialStep_s > 0.0 ? settings_.initialStep_s : initialStep(ws, t0_s, tEnd_s);
  double t_s = t0_s;
  double errPrevious = 1e-4;  // HNW's start value for the PI controller's memory
  bool lastRejected = false;
  const int endSlot = tableau_.endDerivativeSlot();

  while (t_s < tEnd_s) {
    if (stats_.acceptedSteps + stats_.rejectedSteps >= settings_.maxSteps)
      throw StepSizeError(prefix + "more than maxSteps = " + std::to_string(settings_.maxSteps) +
                              " steps needed; stopped at t = " + formatNumber(t_s) + " s with step " +
                              formatNumber(h_s) + " s",
                          t_s);
    if (settings_.maxStep_s > 0.0) h_s = std::min(h_s, settings_.maxStep_s);
    // A step that no longer changes t (possible when minStep_s = 0) counts as too small.
    if (settings_.adaptive && (h_s < settings_.minStep_s || t_s + h_s == t_s))
      throw StepSizeError(prefix + "step size " + formatNumber(h_s) + " s fell below the minimum " +
                              formatNumber(settings_.minStep_s) + " s at t = " + formatNumber(t_s) + " s",
                          t_s);
    // The last step ends exactly at the last output time; a sliver left by rounding joins it.
    bool last = false;
    if (t_s + h_s >= tEnd_s - 1e-10 * h_s) {
      h_s = tEnd_s - t_s;
      last = true;
    }

    const double err = attemptStep(ws, t_s, h_s);
    if (!settings_.adaptive && !std::isfinite(err))
      throw StepSizeError(prefix + "non-finite state in fixed-step mode (step " + formatNumber(h_s) +
                              " s) at t = " + formatNumber(t_s) + " s",
                          t_s);
    if (settings_.adaptive && !(err <= 1.0)) {
      ++stats_.rejectedSteps;
      ++stats_.errorTestFailures;
      const double shrink = std::isfinite(err)
                                ? std::max(controller_.maxShrink,
                                           controller_.safety * std::pow(err, -controller_.shrinkExponent))
                                : controller_.maxShrink;
      h_s *= std::min(shrink, 1.0);
      lastRejected = true;
      continue;
    }

    const double tNew_s = last ? tEnd_s : t_s + h_s;
    if (!tableau_.firstSameAsLast) rhs(tNew_s, ws.yNew, ws.k[endSlot]);
    ++stats_.acceptedSteps;
    stats_.lastStep_s = h_s;
    if (onStep) onStep(tNew_s, std::span<const double>(ws.yNew, un));

    while (next < outputTimes_s.size() && outputTimes_s[next] <= tNew_s) {
      const double tOut_s = outputTimes_s[next];
      const double* yAtOut = ws.yNew;
      if (tOut_s < tNew_s) {
        evaluateDense(ws, h_s, (tOut_s - t_s) / h_s, ws.yOut);
        yAtOut = ws.yOut;
      }
      if (onOutput && !onOutput(tOut_s, std::span<const double>(yAtOut, un))) return tOut_s;
      ++next;
    }

    if (settings_.adaptive) {
      double growth = controller_.safety * std::pow(std::max(err, 1e-10), -controller_.alpha) *
                      std::pow(errPrevious, controller_.beta);
      growth = std::clamp(growth, controller_.minGrowth, controller_.maxGrowth);
      if (lastRejected) growth = std::min(growth, 1.0);  // HNW: no growth right after a rejection
      errPrevious = std::max(err, 1e-4);
      h_s *= growth;
    }
    lastRejected = false;
    std::swap(ws.y, ws.yNew);
    std::swap(ws.k[0], ws.k[endSlot]);
    t_s = tNew_s;
  }
  return tEnd_s;
}

}  // namespace buoysim
