// The checks at the buoy (issue 23, item 3), from each run's buoy samples
// (analysis/checks/mooring_record.hpp):
//
// - reserve buoyancy: the least freeboard (the buoy's top above the water beside it) over every
//   run, at least minimum_freeboard_m; and the share of the samples with the top awash
//   (freeboard <= 0), its largest over the runs, at most maximum_awash_share. The check holds
//   when both do; it is governed by the freeboard unless only the time awash fails.
// - watch circle: the largest horizontal distance of the buoy from where the anchor lay at the
//   window's start (analysis/watch_circle.hpp), over the runs, at most the allowed radius.
// - light tilt: a spar's largest tilt from the vertical over the runs, at most the allowed
//   angle (the light's beam still reaches the horizon within its vertical divergence).
#pragma once

#include <span>

#include "analysis/checks/check_verdict.hpp"
#include "analysis/checks/mooring_record.hpp"

namespace buoysim {

struct BuoySummary {
  double leastFreeboard_m = 0.0;   // NaN without freeboard samples
  double leastFreeboardTime_s = 0.0;
  double awashShare = 0.0;
  double firstAwashTime_s = 0.0;   // NaN when never awash
  double maxOffset_m = 0.0;        // from the anchor
  double maxOffsetTime_s = 0.0;
  double maxTilt_deg = 0.0;        // NaN for a buoy that does not tilt (no tilt samples)
  double maxTiltTime_s = 0.0;
};

// Throws std::invalid_argument for a record with no samples or a buoy series of another length
// than its times (freeboard and tilt may be empty).
BuoySummary summariseBuoy(const MooringRecord& record);

struct ReserveBuoyancy {
  CheckResult freeboard;  // AtLeast minimumFreeboard_m
  CheckResult awash;      // AtMost maximumAwashShare
  CheckResult governing;  // the freeboard, or the time awash when it alone fails
};
// Throws std::invalid_argument for no runs or a run without freeboard samples.
ReserveBuoyancy checkReserveBuoyancy(std::span<const BuoySummary> runs, double minimumFreeboard_m,
                                     double maximumAwashShare);
CheckResult checkWatchCircle(std::span<const BuoySummary> runs, double allowedRadius_m);
// Throws std::invalid_argument for a run without tilt samples.
CheckResult checkLightTilt(std::span<const BuoySummary> runs, double allowedTilt_deg);

}  // namespace buoysim
