// The generalised-alpha method (Chung & Hulbert 1993, "A time integration algorithm for
// structural dynamics with improved numerical dissipation", J. Appl. Mech. 60, 371-375) for a
// second-order block chain (OdeProblem::kinematicBlockSize: blocks [q, v], dq/dt = v,
// dv/dt = f(t, q, v)), at a fixed step h, as CableDyn and OrcaFlex's implicit scheme use it.
//
// With the algorithmic accelerations a_n, each step solves
//   (1 - am) a_{n+1} + am a_n = f(t_n + (1 - af) h, (1 - af) q_{n+1} + af q_n, (1 - af) v_{n+1} + af v_n),
//   q_{n+1} = q_n + h v_n + h^2 ((1/2 - beta) a_n + beta a_{n+1}),
//   v_{n+1} = v_n + h ((1 - gamma) a_n + gamma a_{n+1}),
// with am = (2 rho - 1) / (rho + 1), af = rho / (rho + 1), gamma = 1/2 - am + af,
// beta = (1 - am + af)^2 / 4 for the spectral radius rho = rho_inf in [0, 1] at h omega -> inf:
// second order for the motion the step resolves, and numerical damping of the modes it does
// not (a line's axial modes, ~1e3 rad/s) from rho_inf = 1 (none: the trapezoidal rule) to 0
// (annihilated in one step). Newton's method on a_{n+1}, its matrix
//   I - (1 - af) gamma h / (1 - am) df/dv - (1 - af) beta h^2 / (1 - am) df/dq
// factored by the kinematic block solver (kinematic_block_solver.hpp) at each step's
// prediction, and again if Newton stalls; a step whose Newton iteration does not converge is
// taken as two half steps, down to minStep_s. There is no error control: the step is the
// scene's choice, and its error is measured (bench_simulation) against a converged run.
#pragma once

#include "core/solver/ode.hpp"

namespace buoysim {

class GeneralizedAlpha final : public Integrator {
 public:
  // Needs problem.kinematicBlockSize > 0, settings.fixedStep_s > 0 and 0 <= rhoInfinity <= 1;
  // rtol and atol are Newton's tolerance (a correction below 1e-3 of them ends the iteration).
  // Throws std::invalid_argument otherwise.
  GeneralizedAlpha(OdeProblem problem, IntegratorSettings settings);

  // Steps of fixedStep_s (the last one shortened to end at the last output time). Per step:
  // onStep(t1, y1), then every output time in (t0, t1] from the cubic Hermite interpolant of
  // the step's ends (q with v, v with the algorithmic accelerations).
  double integrate(double t0_s, std::span<const double> y0, std::span<const double> outputTimes_s,
                   const StepCallback& onStep, const OutputCallback& onOutput) override;
  const IntegratorStats& stats() const override { return stats_; }
  const char* name() const override { return "generalised-alpha"; }

 private:
  struct Workspace;
  // Takes a step of h_s from (t_s, ws.y, ws.acceleration) into ws.yNew and
  // ws.accelerationNew; false if Newton's iteration did not converge.
  bool attemptStep(Workspace& ws, double t_s, double h_s);

  OdeProblem problem_;
  IntegratorSettings settings_;
  IntegratorStats stats_;
  double alphaM_ = 0.0, alphaF_ = 0.0, gamma_ = 0.0, beta_ = 0.0;
};

}  // namespace buoysim
