// The report's figure of each check: every run's own value of the check (a marker per run,
// the site's conditions and the design storms' seeds in two colours) against the criterion's
// limit (a dashed line), so that a reviewer sees which runs come near it. Drawn with the
// figures' house style (plot/) as SVG, for the report to inline, with the plotted data beside
// it as CSV:
//
//   <directory>/check_<key>.svg, check_<key>.csv
#pragma once

#include <filesystem>

#include "report/report_document.hpp"
#include "study/assessment/assessment_file.hpp"
#include "study/assessment/assessment_verdicts.hpp"

namespace buoysim::study {

ReportFigure assessmentCheckFigure(const Assessment& assessment, const AssessmentCheck& check,
                                   const std::filesystem::path& directory);

}  // namespace buoysim::study
