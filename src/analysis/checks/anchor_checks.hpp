// The checks at the line's lower end (issue 23, item 3), from each run's pull of the line on
// the anchor along its last element (analysis/checks/mooring_record.hpp):
//
// - sinker holding: the friction the seabed can give, mu (W' - V), over the horizontal pull H,
//       F = mu (W' - V) / H      W' the sinker's submerged weight, V the pull's upward part,
//   its least value over every sample of every run, at least 1.5 (IALA G1066). A sample whose
//   pull lifts the whole weight (V >= W') holds nothing: F = 0. Hydrodynamic loads on the
//   block itself are not counted (the block sits in the bed's boundary layer).
// - uplift at the anchor: the share of the samples during which the pull points up by more
//   than a tolerance angle atan(V / H) > tol (the seabed spring lets a grounded node sit a
//   little below or above the bed: 1 deg by default); at most maximum_share (0 by default).
// - chain on the seabed: the grounded length next to the anchor at the instant of the run's
//   largest horizontal pull, its least over the runs, at least minimum_length_m.
#pragma once

#include <span>

#include "analysis/checks/check_verdict.hpp"
#include "analysis/checks/mooring_record.hpp"

namespace buoysim {

// One run's anchor loads reduced for the checks.
struct AnchorLoadSummary {
  double leastHolding = 0.0;          // F, +infinity when no sample pulls horizontally
  double leastHoldingTime_s = 0.0;
  double upliftShare = 0.0;           // of the samples
  double firstUpliftTime_s = 0.0;     // NaN when none
  double maxHorizontal_N = 0.0;
  double maxHorizontalTime_s = 0.0;
  double groundedAtMaxHorizontal_m = 0.0;
};

// submergedWeight_N >= 0 and friction >= 0 (both 0 for a fixed anchor: its holding is not
// checked), upliftTolerance_deg in [0, 90). Throws std::invalid_argument for a record whose
// anchor series do not match its times, one with no samples, or those inputs out of range.
AnchorLoadSummary summariseAnchorLoads(const MooringRecord& record, double submergedWeight_N, double friction,
                                       double upliftTolerance_deg);

// Least holding factor over the runs, AtLeast minimumFactor.
CheckResult checkSinkerHolding(std::span<const AnchorLoadSummary> runs, double minimumFactor);
// Largest uplift share over the runs, AtMost maximumShare; no location when no run lifts the anchor.
CheckResult checkAnchorUplift(std::span<const AnchorLoadSummary> runs, double maximumShare);
// Least grounded length at the largest pull over the runs, AtLeast minimumLength_m.
CheckResult checkChainOnSeabed(std::span<const AnchorLoadSummary> runs, double minimumLength_m);

}  // namespace buoysim
