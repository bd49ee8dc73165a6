// The run that governs a check over many runs: the one whose own value is least (a check of
// CriterionSense::AtLeast: factors, lengths, freeboards) or largest (AtMost: radii, tilts,
// shares of time); the first such run on a tie.
#pragma once

#include <cstddef>
#include <span>

#include "analysis/checks/check_verdict.hpp"

namespace buoysim {

template <class Summary>
std::size_t worstRun(std::span<const Summary> runs, double Summary::*value, CriterionSense sense) {
  std::size_t worst = 0;
  for (std::size_t r = 1; r < runs.size(); ++r) {
    const double candidate = runs[r].*value;
    const double current = runs[worst].*value;
    if (sense == CriterionSense::AtLeast ? candidate < current : candidate > current) worst = r;
  }
  return worst;
}

}  // namespace buoysim
