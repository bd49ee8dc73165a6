// Whether a converged static equilibrium is one the line can carry. A solver converges just
// as well in a current no rope survives: at 50 m/s the paper's rope "balances" at 81 x its
// breaking strength, stretched 19-fold, and dynamics started from there only diverge. Such
// an equilibrium is no answer, and no run may start from it.
#pragma once

#include <optional>
#include <span>
#include <string>

#include "core/model/model.hpp"

namespace buoysim {

struct StaticsValidityProblem {
  enum class Kind {
    PastBreakingStrength,  // T > B_s
    PastStrainLimit        // strain beyond the range where the element's tension law is defined
  };
  Kind kind = Kind::PastBreakingStrength;
  int element = -1;  // joins node `element` (towards the buoy) and node `element + 1`
  double tension_N = 0.0;
  double strain = 0.0;
  double breakingStrength_N = 0.0;  // B_s of the element
  double strainLimit = 0.0;         // where its tension law ends (synthetic::kFitLimitStrain)
  std::string message;              // one line, naming the element, its load against the limit and the current
};

// The worst element of the equilibrium: the one most loaded against its breaking strength if
// any passes it, else the one stretched furthest past its law's strain limit; nothing when
// every element is within both. tension_N and strain hold one entry per element (the
// statics' Frame). Only synthetic elements have a breaking strength and a strain limit
// (scenes give B_s to synthetic segments alone; eq. 3 holds at any strain); linear ones
// are never a problem here.
std::optional<StaticsValidityProblem> checkStaticsValidity(const Model& model, std::span<const double> tension_N,
                                                           std::span<const double> strain);

}  // namespace buoysim
