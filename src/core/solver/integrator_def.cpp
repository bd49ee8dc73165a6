#include "core/solver/integrator_def.hpp"

namespace buoysim {

const char* toString(IntegratorMethod method) {
  switch (method) {
    case IntegratorMethod::Dopri5: return "dopri5";
    case IntegratorMethod::CashKarp: return "cashkarp";
    case IntegratorMethod::Bdf2: return "bdf2";
    case IntegratorMethod::GeneralizedAlpha: return "generalized_alpha";
  }
  return "unknown";
}

}  // namespace buoysim
