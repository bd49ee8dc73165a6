// Which integrator advances f(t, y) and how tightly: the solver's own settings, with
// nothing of ropes or buoys in them (a SimulationDef holds one).
#pragma once

namespace buoysim {

enum class IntegratorMethod {
  Dopri5,   // explicit Dormand-Prince 5(4) with dense output: the paper-faithful reference
  CashKarp, // explicit Cash-Karp 5(4), as in the paper (Numerical Recipes)
  Bdf2,     // CVODE BDF capped at order 2 (A-stable) with a band linear solver: the fast one
  GeneralizedAlpha  // fixed-step generalised-alpha (Chung & Hulbert): numerical damping of unresolved modes
};

struct IntegratorDef {
  IntegratorMethod method = IntegratorMethod::Bdf2;
  double rtol = 7.0e-6;  // BDF2 here: top-tension statistics within 0.1 % of a 100x tighter run
  double atol = 7.0e-6;  // m and m/s
  double max_step_s = 0.5;     // upper bound on the step
  double min_step_s = 1.0e-9;  // a step below this stops the run (divergence)
  double step_s = 1.0e-3;      // generalized_alpha: the fixed step
  double rho_infinity = 0.8;   // generalized_alpha: spectral radius at h omega -> infinity, in [0, 1]
};

// The method's word in scenes and reports ("bdf2").
const char* toString(IntegratorMethod method);

}  // namespace buoysim
