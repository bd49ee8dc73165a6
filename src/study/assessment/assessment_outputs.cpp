#include "study/assessment/assessment_outputs.hpp"

#include <chrono>

#include "io/atomic_file.hpp"
#include "report/pdf_printer.hpp"
#include "report/report_document.hpp"
#include "study/assessment/assessment_report.hpp"
#include "study/assessment/assessment_video.hpp"

namespace buoysim::study {

std::filesystem::path defaultAssessmentOutputDir(const Assessment& assessment) {
  return std::filesystem::path("output") / assessment.name;
}

std::optional<AssessmentOutputs> writeAssessmentOutputs(const Assessment& assessment, const AssessmentRuns& runs,
                                                        const std::filesystem::path& outputDir,
                                                        const AssessmentOutputOptions& options,
                                                        const RunControl& control) {
  std::optional<AssessmentVideo> video;
  if (options.video) {
    video = renderDesignStormVideo(assessment, runs, outputDir / kAssessmentVideoFolder, control);
    if (control.stopAsked()) return std::nullopt;
  }
  const auto started = std::chrono::steady_clock::now();
  AssessmentOutputs outputs;
  outputs.checks = assessmentChecks(assessment, runs);
  outputs.report = outputDir / kAssessmentReportName;
  outputs.verdicts = outputDir / kAssessmentVerdictsName;
  writeReport(assessmentReport(assessment, runs, outputs.checks, outputDir / "figures", video), outputs.report);
  writeFileAtomically(outputs.verdicts, assessmentJson(assessment, outputs.checks).dump(2) + "\n");
  if (options.pdf) {
    outputs.pdf = outputDir / kAssessmentPdfName;
    printHtmlToPdf(outputs.report, *outputs.pdf);
  }
  outputs.report_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return outputs;
}

}  // namespace buoysim::study
