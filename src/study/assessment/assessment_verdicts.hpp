// An assessment's checks over its runs (analysis/checks/ on the runs' reductions): one
// verdict per check the file names, in the file's table order, each with the segment results
// behind it where the check is per segment (line safety, fatigue).
#pragma once

#include <string>
#include <vector>

#include "analysis/checks/check_verdict.hpp"
#include "study/assessment/assessment_file.hpp"
#include "study/assessment/assessment_runs.hpp"

namespace buoysim::study {

struct AssessmentCheck {
  std::string key;        // the file's: "line_safety"
  std::string title;      // for a reviewer: "Line safety factor"
  std::string criterion;  // "proof load / maximum tension >= 5"
  std::string source;     // "IALA G1066; CALMAR"
  std::string unit;       // of the value: "" (a factor), "m", "deg", "years", "% of the time"
  double displayScale = 1.0;  // value x scale in the report (a share as a percentage)
  CheckResult governing;
  std::vector<CheckResult> segments;  // line safety and fatigue: one per segment
  std::vector<double> segmentAnnualDamage;  // fatigue: of each segment's worst element
  std::vector<CheckResult> parts;     // reserve buoyancy: the freeboard, then the time awash
  // Each run's own value of the check (the report's figure), in the governing value's unit
  // before displayScale: its least factor, largest offset, ...; fatigue: the annual damage the
  // run adds to the governing element (the runs' values sum to its annual damage).
  std::vector<double> perRun;
};

// Throws std::invalid_argument when a run did not complete (its verdicts would be missing).
std::vector<AssessmentCheck> assessmentChecks(const Assessment& assessment, const AssessmentRuns& runs);

}  // namespace buoysim::study
