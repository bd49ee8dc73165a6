// The assessment's outputs (buoysim assess): the report document for a reviewer
// (report/report_document.hpp: the verdict table first, then per check its numbers, the
// conditions and their statistics, the fatigue table, the scene's parameters with their units
// and origins, the software's version and the input files' SHA-256), and assessment.json, the
// same verdicts for a program.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/report_document.hpp"
#include "study/assessment/assessment_file.hpp"
#include "study/assessment/assessment_runs.hpp"
#include "study/assessment/assessment_verdicts.hpp"
#include "study/assessment/assessment_video.hpp"

namespace buoysim::study {

// The checks' figures are written into figureDirectory (study/assessment/assessment_figures.hpp);
// the design storm's video, when there is one, is embedded in the section on the conditions.
ReportDocument assessmentReport(const Assessment& assessment, const AssessmentRuns& runs,
                                const std::vector<AssessmentCheck>& checks, const std::filesystem::path& figureDirectory,
                                const std::optional<AssessmentVideo>& video);

// One entry per check: key, title, criterion, pass, value, limit, margin, where (run id,
// condition, seed, segment, element, time_s).
nlohmann::json assessmentJson(const Assessment& assessment, const std::vector<AssessmentCheck>& checks);

}  // namespace buoysim::study
