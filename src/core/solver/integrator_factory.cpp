// makeIntegrator: the one place that maps IntegratorMethod to an implementation.
#include <memory>
#include <stdexcept>
#include <string>

#include "core/solver/cvode_bdf.hpp"
#include "core/solver/explicit_rk.hpp"
#include "core/solver/generalized_alpha.hpp"
#include "core/solver/ode.hpp"

namespace buoysim {

std::unique_ptr<Integrator> makeIntegrator(const OdeProblem& problem, const IntegratorSettings& settings) {
  switch (settings.method) {
    case IntegratorMethod::Dopri5:
      return std::make_unique<ExplicitRungeKutta>(problem, settings, dormandPrince54(),
                                                  dormandPrinceController());
    case IntegratorMethod::CashKarp:
      return std::make_unique<ExplicitRungeKutta>(problem, settings, cashKarp54(), cashKarpController());
    case IntegratorMethod::Bdf2:
      return std::make_unique<CvodeBdf>(problem, settings);
    case IntegratorMethod::GeneralizedAlpha:
      return std::make_unique<GeneralizedAlpha>(problem, settings);
  }
  throw std::invalid_argument("makeIntegrator: unknown integrator method " +
                              std::to_string(static_cast<int>(settings.method)));
}

}  // namespace buoysim
