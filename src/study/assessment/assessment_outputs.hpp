// What an assessment writes once its runs are made or read back, the same for both front ends
// (`buoysim assess`, app/assess_command.cpp; buoysim.assess, python/py_assess.cpp): the design
// storm's video (unless left out), the checks, report.html, assessment.json and, when asked,
// report.pdf. The report is written from the runs' reductions alone, so a run made here, in a
// shard or on a Dask worker gives the same bytes.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

#include "study/assessment/assessment_file.hpp"
#include "study/assessment/assessment_runs.hpp"
#include "study/assessment/assessment_verdicts.hpp"
#include "study/run_control.hpp"

namespace buoysim::study {

inline constexpr std::string_view kAssessmentReportName = "report.html";
inline constexpr std::string_view kAssessmentPdfName = "report.pdf";
inline constexpr std::string_view kAssessmentVerdictsName = "assessment.json";
inline constexpr std::string_view kAssessmentVideoFolder = "video";

// The names claimOutputDir guards for an assessment (its cache is not one: the same command
// resumes into a folder that holds only the cache).
inline constexpr std::array<std::string_view, 4> kAssessmentOutputNames{kAssessmentReportName, kAssessmentPdfName,
                                                                        kAssessmentVerdictsName, kAssessmentVideoFolder};

// output/<assessment name>, where an assessment writes when no folder is given.
std::filesystem::path defaultAssessmentOutputDir(const Assessment& assessment);

struct AssessmentOutputOptions {
  bool video = true;  // the design storm's video (false: --no-video)
  bool pdf = false;   // also report.pdf (headless Chromium)
};

struct AssessmentOutputs {
  std::vector<AssessmentCheck> checks;
  std::filesystem::path report;
  std::filesystem::path verdicts;
  std::optional<std::filesystem::path> pdf;
  double report_s = 0.0;  // wall time of the checks, the report and the PDF (not the video)
};

// Writes the outputs of runs whose every run completed (runAssessment's, unsharded) into
// outputDir. Nothing (and no report) when control stopped the video.
std::optional<AssessmentOutputs> writeAssessmentOutputs(const Assessment& assessment, const AssessmentRuns& runs,
                                                        const std::filesystem::path& outputDir,
                                                        const AssessmentOutputOptions& options,
                                                        const RunControl& control);

}  // namespace buoysim::study
