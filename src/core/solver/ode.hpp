// Generic initial-value-problem integration: the integrators see only f(t, y) and, for
// the implicit method, the band structure of its Jacobian. They know nothing of ropes.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/solver/kinematic_matrix.hpp"
#include "core/solver/integrator_def.hpp"

namespace buoysim {

// dy/dt = f(t, y). Must not throw for finite y; may throw for non-finite input.
using RhsFunction = std::function<void(double t_s, std::span<const double> y, std::span<double> dydt)>;
// The v rows of a second-order block chain's Jacobian at (t, y): writes the vq and vv blocks
// of `jacobian` inside the chain, into a matrix the caller has zeroed and whose q rows it has
// set (qq = 0, qv = 1). Same rules as RhsFunction for throwing.
using KinematicJacobianFunction =
    std::function<void(double t_s, std::span<const double> y, KinematicMatrix& jacobian)>;

struct OdeProblem {
  int dimension = 0;
  RhsFunction rhs;
  // Half-bandwidths of df/dy (rows i depend on columns i-lower .. i+upper); -1 = dense.
  int lowerBandwidth = -1;
  int upperBandwidth = -1;
  // Optional structure of a second-order system: y is a sequence of blocks of 2k entries,
  // [q (k), v (k)], with dq/dt = v exactly and each block's dv/dt depending only on its own
  // and its two neighbouring blocks. 0 = no such structure. With it, the implicit method
  // solves its Newton systems on the k-by-k block-tridiagonal reduced matrix instead of the
  // band matrix, assembled in a KinematicMatrix, and forms the Jacobian with
  // kinematicJacobian if given, else with 3 * 2k difference quotients.
  int kinematicBlockSize = 0;
  // With kinematicBlockSize: block 0's dv/dt also depends on block 2 (KinematicMatrix's head
  // reach: a rigid body at the head of the chain). Needs at least 3 blocks.
  bool kinematicHeadReach = false;
  KinematicJacobianFunction kinematicJacobian;
  // How the step control measures errors (ErrorGroups); empty = component by component.
  std::vector<int> errorGroupOf;
};

// The integrators' error measure. Components fall into groups (group g = errorGroupOf[m] of
// component m; groups numbered 0..G-1); a group's error is the Euclidean norm of its
// components' errors, scaled by atol + rtol x the Euclidean norm of its values, and the
// measure is the RMS of the scaled group errors over the G groups. One group per component
// is the usual component-wise weighted RMS norm. Grouping the horizontal components of a
// vector makes the measure invariant under rotations about the vertical, and blind to
// horizontal components that stay exactly zero: a 2-D problem embedded in 3-D is then
// stepped exactly as in 2-D.
class ErrorMeasure {
 public:
  ErrorMeasure(std::vector<int> groupOf, int dimension, double rtol, double atol);

  int groupCount() const { return groupCount_; }
  // sqrt(1/G sum_g (|e_g| / (atol + rtol max(|a_g|, |b_g|)))^2); infinity if not finite.
  double norm(const double* error, const double* a, const double* b) const;
  // The same measure with b = a.
  double norm(const double* error, const double* a) const { return norm(error, a, a); }
  // CVODE's form of the measure: per-component weights w = 1 / (atol + rtol |y_g|) and the
  // weighted norm sqrt(1/G sum_m (v_m w_m)^2) of a vector v with them.
  void weights(const double* y, double* w) const;
  double weightedNorm(const double* v, const double* w) const;

 private:
  std::vector<int> groupOf_;
  int dimension_;
  int groupCount_;
  double rtol_, atol_;
  mutable std::vector<double> errorSquares_, valueSquaresA_, valueSquaresB_;
};

struct IntegratorSettings {
  IntegratorMethod method = IntegratorMethod::Dopri5;
  double rtol = 1e-6;
  double atol = 1e-6;
  double initialStep_s = 0.0;  // 0 = chosen by the integrator
  double maxStep_s = 0.0;      // 0 = unbounded
  double minStep_s = 1e-12;    // a step size below this throws StepSizeError
  long maxSteps = 100000000;   // total internal steps before giving up (throws StepSizeError)
  // The generalised-alpha method's fixed step and spectral radius at infinity
  // (generalized_alpha.hpp); unused by the others.
  double fixedStep_s = 0.0;
  double rhoInfinity = 0.8;
  // false: every step is initialStep_s long (the last one ends at the final output) and
  // accepted without error control, through the same step code; explicit methods only
  // (convergence-order tests). Bdf2 rejects it.
  bool adaptive = true;
  // Count, for every component, the accepted steps whose weighted local error estimate is
  // largest there (IntegratorStats::errorLeaderSteps): which part of the state the step control
  // resolves. CVODE BDF only (the others leave the counts empty); it observes, it does not steer.
  bool recordErrorLeaders = false;
};

struct IntegratorStats {
  long acceptedSteps = 0;
  long rejectedSteps = 0;
  long rhsEvaluations = 0;  // including those for difference-quotient Jacobians
  long jacobianEvaluations = 0;
  long linearSolves = 0;
  double lastStep_s = 0.0;
  // The rejected steps by cause (they add up to rejectedSteps): the error test failed, or
  // Newton's iteration did not converge (generalised-alpha: its halvings).
  long errorTestFailures = 0;
  long nonlinearSolveFailures = 0;
  // CVODE: every Newton iteration that did not converge, also those it recovered from with a
  // fresh Jacobian at the same step (so >= nonlinearSolveFailures).
  long newtonConvergenceFailures = 0;
  // With IntegratorSettings::recordErrorLeaders: per component, the accepted steps whose
  // weighted local error |e_m| w_m was the largest of the state's at that step.
  std::vector<long> errorLeaderSteps;
};

// The step size collapsed, or too many steps were needed.
class StepSizeError : public std::runtime_error {
 public:
  StepSizeError(const std::string& what, double t_s) : std::runtime_error(what), time_s(t_s) {}
  double time_s;
};

// Called after every accepted step with the state at its end (the step's end time).
// May change the problem's parameters as long as f(t, y) at this point stays the same
// (the rope's strain memory satisfies that). May throw to stop the integration.
using StepCallback = std::function<void(double t_s, std::span<const double> y)>;
// Called at each requested output time with the (dense-output) state there.
// Return false to stop early (e.g. after an interrupt).
using OutputCallback = std::function<bool(double t_s, std::span<const double> y)>;

class Integrator {
 public:
  virtual ~Integrator() = default;
  // Integrate from (t0, y0) through the increasing output times (all >= t0; an output at
  // t0 is reported from y0). Returns the time reached (the last output time unless stopped).
  virtual double integrate(double t0_s, std::span<const double> y0,
                           std::span<const double> outputTimes_s, const StepCallback& onStep,
                           const OutputCallback& onOutput) = 0;
  virtual const IntegratorStats& stats() const = 0;
  virtual const char* name() const = 0;
};

// Checks integrate()'s arguments (y0's size, finite start, increasing output times >= t0);
// throws std::invalid_argument with `prefix` (the integrator's name) on the message.
void checkIntegrateArguments(const std::string& prefix, int dimension, double t0_s, std::span<const double> y0,
                             std::span<const double> outputTimes_s);

// Reports the outputs at t0 from y0 itself. Returns the index of the first output still to
// come, or nothing if onOutput asked to stop.
std::optional<size_t> reportOutputsAtStart(double t0_s, std::span<const double> y0,
                                           std::span<const double> outputTimes_s, const OutputCallback& onOutput);

std::unique_ptr<Integrator> makeIntegrator(const OdeProblem& problem, const IntegratorSettings& settings);

}  // namespace buoysim
