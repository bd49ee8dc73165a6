// The verdict of one design check (issue 23): the governing value against its criterion, pass
// or fail, the margin, and where the value occurs (which run, segment, element and time).
// The checks (line_tension_check, anchor_checks, buoy_checks, fatigue_check) are pure
// functions of recorded runs; the study names a run's condition and seed.
#pragma once

#include <limits>

namespace buoysim {

enum class CriterionSense {
  AtLeast,  // value >= limit passes (a safety factor, a fatigue life, a freeboard)
  AtMost    // value <= limit passes (a radius, a tilt, a share of time)
};

struct CriterionVerdict {
  bool pass = false;
  double value = 0.0;   // the governing value, in the criterion's unit
  double limit = 0.0;   // the criterion
  CriterionSense sense = CriterionSense::AtLeast;
  // The reserve, positive when the check passes, negative when it fails, relative to the limit:
  // (value - limit) / limit at least, (limit - value) / limit at most; with a limit of 0
  // (e.g. no time awash allowed) the difference itself, limit - value or value - limit.
  double margin = 0.0;
};

// value exactly at the limit passes (">= 5" holds at 5). Throws std::invalid_argument for a
// value or limit that is NaN (an infinite value, a life with no damage, is allowed).
CriterionVerdict verdictOf(double value, CriterionSense sense, double limit);

// Where a governing value occurs; -1 (and NaN) for what does not apply.
struct CheckLocation {
  int run = -1;      // into the runs the check was given
  int segment = -1;  // line.segments[i]
  int element = -1;  // element e joins nodes e and e + 1, from the buoy
  double time_s = std::numeric_limits<double>::quiet_NaN();
};

struct CheckResult {
  CriterionVerdict verdict;
  CheckLocation where;
};

}  // namespace buoysim
