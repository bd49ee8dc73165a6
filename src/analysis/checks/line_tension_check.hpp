// The line safety factor (issue 23, item 3): per segment, its strength (proof load or breaking
// strength, the assessment's choice) over the largest tension any of its elements carries in
// any run, against a minimum factor (IALA G1066 / CALMAR: 5 on the chain's proof load).
//
// The tension is either the largest sample of each run's analysis window, or the Rayleigh most
// probable maximum (MPM) of each element over the storm duration, mean + sigma sqrt(2 ln(T_s /
// T_z)) with T_z the element's own mean zero-up-crossing period (analysis/extreme_statistics).
#pragma once

#include <span>
#include <vector>

#include "analysis/checks/check_verdict.hpp"
#include "analysis/checks/mooring_record.hpp"

namespace buoysim {

// One segment's extremes in one run.
struct SegmentTensionExtreme {
  double max_N = 0.0;            // the largest sample of any of its elements
  double maxTime_s = 0.0;        // its first time
  int maxElement = -1;
  double mostProbableMaximum_N = 0.0;  // the largest MPM of its elements
  int mpmElement = -1;
};

// Per segment s (0 .. segmentCount - 1) of the elements e with segmentOfElement[e] == s.
// Throws std::invalid_argument when the record's elements and segmentOfElement disagree, a
// segment index is outside the count, or the record has no samples.
std::vector<SegmentTensionExtreme> segmentTensionExtremes(const MooringRecord& record,
                                                         std::span<const int> segmentOfElement, int segmentCount,
                                                         double stormDuration_s);

enum class LineTensionStatistic { Max, MostProbableMaximum };

struct LineSafety {
  std::vector<CheckResult> segments;  // factor strength / tension, AtLeast minimumFactor
  CheckResult governing;              // the segment of least margin
};

// runs[r][s]: segment s's extremes in run r; strength_N[s] > 0 the strength the factor divides.
// Throws std::invalid_argument for no runs, runs of another segment count, a strength that is
// not positive or a minimum factor that is not.
LineSafety checkLineSafety(std::span<const std::vector<SegmentTensionExtreme>> runs, std::span<const double> strength_N,
                           double minimumFactor, LineTensionStatistic statistic);

}  // namespace buoysim
