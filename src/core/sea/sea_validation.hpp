// The sea's part of validateModelDef (model_validation.hpp): waves and the current.
#pragma once

#include "core/model/model_def.hpp"
#include "core/model/validation_issues.hpp"

namespace buoysim {

// waterValid: the depth and gravity are usable (the dispersion relation needs them).
void validateWaves(const ModelDef& def, bool waterValid, IssueList& issues);
void validateCurrent(const ModelDef& def, bool waterValid, IssueList& issues);

}  // namespace buoysim
