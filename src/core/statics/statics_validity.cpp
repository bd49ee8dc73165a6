#include "core/statics/statics_validity.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "core/line/tension_law.hpp"

namespace buoysim {

namespace {

std::string describe(const Model& model, const StaticsValidityProblem& problem) {
  const std::string element = fmt::format("statics: element {} (nodes {}-{})", problem.element, problem.element,
                                          problem.element + 1);
  const std::string load = fmt::format("{:.3g} N = {:.3g} x its breaking strength B_s = {:.3g} N", problem.tension_N,
                                       problem.tension_N / problem.breakingStrength_N, problem.breakingStrength_N);
  const CurrentProfile& profile = model.ocean.current();
  const std::string current =
      profile.type() == CurrentProfileType::Uniform
          ? fmt::format("in the current of {:.3g} m/s", profile.surfaceSpeed_m_s())
          : fmt::format("in the {} current of {:.3g} m/s at the surface", toString(profile.type()),
                        profile.surfaceSpeed_m_s());
  if (problem.kind == StaticsValidityProblem::Kind::PastBreakingStrength)
    return fmt::format("{} would carry {} {}; no equilibrium within the rope's strength", element, load, current);
  return fmt::format("{} would stretch to strain {:.3g}, past {:.3g} where its tension law (eq. 9) ends, carrying {} "
                     "{}; no equilibrium within the rope's tension law",
                     element, problem.strain, problem.strainLimit, load, current);
}

}  // namespace

std::optional<StaticsValidityProblem> checkStaticsValidity(const Model& model, std::span<const double> tension_N,
                                                           std::span<const double> strain) {
  const int n = model.elementCount();
  if (static_cast<int>(tension_N.size()) != n || static_cast<int>(strain.size()) != n)
    throw std::invalid_argument(fmt::format("checkStaticsValidity: {} tensions and {} strains for {} elements",
                                            tension_N.size(), strain.size(), n));
  int overloaded = -1;  // the largest T / B_s above 1
  int overstretched = -1;  // the largest strain past the limit
  for (int e = 0; e < n; ++e) {
    if (model.law[e] != TensionLaw::Synthetic) continue;
    const double utilisation = tension_N[e] / model.breakingStrength_N[e];
    if (utilisation > 1.0 && (overloaded < 0 || utilisation > tension_N[overloaded] / model.breakingStrength_N[overloaded]))
      overloaded = e;
    if (strain[e] > synthetic::kFitLimitStrain && (overstretched < 0 || strain[e] > strain[overstretched]))
      overstretched = e;
  }
  const int worst = overloaded >= 0 ? overloaded : overstretched;
  if (worst < 0) return std::nullopt;
  StaticsValidityProblem problem;
  problem.kind = overloaded >= 0 ? StaticsValidityProblem::Kind::PastBreakingStrength
                                 : StaticsValidityProblem::Kind::PastStrainLimit;
  problem.element = worst;
  problem.tension_N = tension_N[worst];
  problem.strain = strain[worst];
  problem.breakingStrength_N = model.breakingStrength_N[worst];
  problem.strainLimit = synthetic::kFitLimitStrain;
  problem.message = describe(model, problem);
  return problem;
}

}  // namespace buoysim
