// Implicit integration with SUNDIALS CVODE: variable-step BDF capped at order 2, Newton
// iteration with a direct linear solver: for a second-order block chain (OdeProblem::
// kinematicBlockSize) the kinematic block solver on a KinematicMatrix, with the problem's
// analytic Jacobian or a difference-quotient one; otherwise band (or dense) LU on CVODE's
// difference-quotient Jacobian.
// Order <= 2 because BDF2 is A-stable: orders 3-5 are not stable at large steps on the
// lightly damped axial modes of the rope (MODEL.md, Numerics). No SUNDIALS type appears here.
#pragma once

#include "core/solver/ode.hpp"

namespace buoysim {

class CvodeBdf final : public Integrator {
 public:
  static constexpr int kMaxOrder = 2;

  // For a problem with kinematicBlockSize (and half-bandwidths) the kinematic block solver on
  // a KinematicMatrix; otherwise the half-bandwidths for a SUNBandMatrix when both are >= 0,
  // else a dense matrix. Throws std::invalid_argument for an unusable problem or settings
  // (including the fixed-step mode, which CVODE does not offer).
  CvodeBdf(OdeProblem problem, IntegratorSettings settings);

  // One CVODE internal step at a time (CV_ONE_STEP), stopping exactly at the last output
  // time. After each step: onStep(t, y), then every output time <= t from CVodeGetDky.
  // CVODE failures throw StepSizeError naming the time and CVODE's flag; an exception from
  // the RHS, onStep or onOutput propagates unchanged.
  double integrate(double t0_s, std::span<const double> y0, std::span<const double> outputTimes_s,
                   const StepCallback& onStep, const OutputCallback& onOutput) override;
  const IntegratorStats& stats() const override { return stats_; }
  const char* name() const override { return "CVODE BDF (order <= 2)"; }

  // True when integrate() uses the band linear solver.
  bool usesBandSolver() const;

 private:
  OdeProblem problem_;
  IntegratorSettings settings_;
  IntegratorStats stats_;
};

}  // namespace buoysim
