#include "study/statics_gate.hpp"

#include <fmt/core.h>

#include <stdexcept>

#include "study/statics_report.hpp"

namespace buoysim::study {

std::optional<StaticsValidityProblem> staticsProblem(const Model& model, const StaticsResult& statics) {
  if (!statics.converged) return std::nullopt;
  return checkStaticsValidity(model, statics.frame.elementTension_N, statics.frame.elementStrain);
}

nlohmann::json staticsProblemJson(const std::optional<StaticsValidityProblem>& problem) {
  if (!problem) return nullptr;
  const bool overloaded = problem->kind == StaticsValidityProblem::Kind::PastBreakingStrength;
  return {{"kind", overloaded ? "past_breaking_strength" : "past_strain_limit"},
          {"element", problem->element},
          {"nodes", {problem->element, problem->element + 1}},
          {"tension_N", problem->tension_N},
          {"breaking_strength_N", problem->breakingStrength_N},
          {"utilisation", problem->tension_N / problem->breakingStrength_N},
          {"strain", problem->strain},
          {"strain_limit", problem->strainLimit},
          {"message", problem->message}};
}

std::optional<std::string> staticsRefusal(const Model& model, const StaticsResult& statics) {
  // From anything but a sound equilibrium the dynamics describe a transient of the solver,
  // not the mooring.
  if (!statics.converged)
    return fmt::format("the static equilibrium did not converge after {} iterations (residual {}, tolerance {:.2e} N): "
                       "no dynamic run",
                       statics.iterations, residualText(statics.residual_N), statics.tolerance_N);
  if (const auto problem = staticsProblem(model, statics)) return problem->message;
  return std::nullopt;
}

void requireStartableStatics(const Model& model, const StaticsResult& statics) {
  if (const auto refusal = staticsRefusal(model, statics)) throw std::runtime_error(*refusal);
}

}  // namespace buoysim::study
