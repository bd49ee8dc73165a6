// Embedded explicit Runge-Kutta pairs with a continuous extension (dense output), driven
// by one step routine that runs adaptively (error control) or at a fixed step (order tests).
// The pairs are data: a Butcher tableau plus the polynomial weights of its dense output.
#pragma once

#include <array>

#include "core/solver/ode.hpp"

namespace buoysim {

inline constexpr int kMaxRkStages = 7;
inline constexpr int kMaxDenseDegree = 5;  // highest power of theta in a dense-output weight

struct ButcherTableau {
  const char* name = "";
  int stages = 0;                // s: stage derivatives k_0 .. k_{s-1} per step
  int order = 0;                 // of b: the propagated solution (local extrapolation)
  int embeddedOrder = 0;         // of bHat: used only for the error estimate
  int denseOrder = 0;            // of the continuous extension
  bool firstSameAsLast = false;  // k_{s-1} = f(t0 + h, y1): it is the next step's k_0
  std::array<double, kMaxRkStages> c{};
  std::array<std::array<double, kMaxRkStages>, kMaxRkStages> a{};  // a[i][j], j < i
  std::array<double, kMaxRkStages> b{};
  std::array<double, kMaxRkStages> bHat{};
  // Continuous extension: y(t0 + theta h) = y0 + h sum_i beta_i(theta) k_i with
  // beta_i(theta) = sum_m dense[i][m] theta^(m+1). The sum runs over denseTerms() slots:
  // the s stages and, for a pair that is not FSAL, k_s = f(t0 + h, y1), which is then
  // also reused as the next step's k_0.
  std::array<std::array<double, kMaxDenseDegree>, kMaxRkStages + 1> dense{};

  int denseTerms() const { return firstSameAsLast ? stages : stages + 1; }
  // The slot holding f(t0 + h, y1) after an accepted step.
  int endDerivativeSlot() const { return firstSameAsLast ? stages - 1 : stages; }
};

// Dormand & Prince 1980 ("A family of embedded Runge-Kutta formulae", J. Comp. Appl. Math. 6),
// 5(4), FSAL, with the 4th-order continuous extension of Hairer, Norsett & Wanner,
// "Solving Ordinary Differential Equations I", 2nd ed., section II.6 (continuous extension).
const ButcherTableau& dormandPrince54();

// Cash & Karp 1990 ("A variable order Runge-Kutta method for initial value problems with
// rapidly varying right-hand sides", ACM TOMS 16), the 5(4) pair as used by Numerical
// Recipes' rkck. The pair has no continuous extension of its own: dense output is the cubic
// Hermite interpolant of y0, y1, f(t0, y0), f(t1, y1) (3rd order, error O(h^4)).
const ButcherTableau& cashKarp54();

// Step-size controller h_new = h * clamp(safety * err^-alpha * errPrevious^beta) on an
// accepted step (beta = 0: the standard controller, HNW II.4; beta > 0: the PI controller of
// Gustafsson, Lundh & Soderlind 1988, BIT 28), and
// h * max(maxShrink, safety * err^-shrinkExponent) on a rejected one.
struct StepControllerDef {
  double safety = 0.9;
  double alpha = 0.2;  // 1/(q+1) - 0.75 beta, q = embedded order
  double beta = 0.0;
  double shrinkExponent = 0.25;
  double minGrowth = 0.2;  // bound on the shrink after an accepted step
  double maxGrowth = 5.0;  // bound on the growth after an accepted step
  double maxShrink = 0.1;  // bound on the shrink after a rejected step
};

// Hairer's DOPRI5 choice: PI controller with beta = 0.04, growth in [0.2, 10].
StepControllerDef dormandPrinceController();
// Numerical Recipes' rkqs: standard controller, grow by at most 5, shrink by at most 10.
StepControllerDef cashKarpController();

class ExplicitRungeKutta final : public Integrator {
 public:
  // Throws std::invalid_argument for an unusable problem or settings.
  ExplicitRungeKutta(OdeProblem problem, IntegratorSettings settings, const ButcherTableau& tableau,
                     const StepControllerDef& controller);

  // Steps never stop at output times: outputs inside a step come from the dense output;
  // only the last step is shortened to end at the last output time. Per accepted step:
  // onStep(t1, y1), then every output time in (t0, t1] in order.
  double integrate(double t0_s, std::span<const double> y0, std::span<const double> outputTimes_s,
                   const StepCallback& onStep, const OutputCallback& onOutput) override;
  const IntegratorStats& stats() const override { return stats_; }
  const char* name() const override { return tableau_.name; }

 private:
  struct Workspace;

  // One attempted step of size h_s from (t_s, y = ws.y) with ws.k[0] = f(t, y): fills the
  // stages and ws.yNew and returns the scaled RMS error norm (infinity when a stage input
  // was not finite, or when the error norm itself is not).
  double attemptStep(Workspace& ws, double t_s, double h_s);
  void evaluateDense(const Workspace& ws, double h_s, double theta, double* yOut) const;
  double initialStep(Workspace& ws, double t0_s, double tEnd_s);
  void rhs(double t_s, const double* y, double* dydt);

  OdeProblem problem_;
  IntegratorSettings settings_;
  ButcherTableau tableau_;
  StepControllerDef controller_;
  IntegratorStats stats_;
};

}  // namespace buoysim
