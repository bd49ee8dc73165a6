// Whether the dynamics may start from a static equilibrium: it must have converged, and the
// line must be able to carry it (core/statics/statics_validity). Every command that starts dynamics
// (simulate, run, render, figures, sweeps) asks here, so that they all refuse alike, and
// `statics` reports the same problem.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/model/model.hpp"
#include "core/statics/statics.hpp"
#include "core/statics/statics_validity.hpp"

namespace buoysim::study {

// What makes a converged equilibrium no answer; nothing for a sound one, and nothing for an
// unconverged one (whose tensions describe no equilibrium at all).
std::optional<StaticsValidityProblem> staticsProblem(const Model& model, const StaticsResult& statics);

// For statics.json and summary.json: null without a problem.
nlohmann::json staticsProblemJson(const std::optional<StaticsValidityProblem>& problem);

// Why no dynamic run may start from the statics, in one line; nothing when it may.
std::optional<std::string> staticsRefusal(const Model& model, const StaticsResult& statics);

// Throws std::runtime_error with the refusal, if there is one.
void requireStartableStatics(const Model& model, const StaticsResult& statics);

}  // namespace buoysim::study
