// The fatigue check (issue 23, items 3 and 4; API RP 2SK 3rd ed., 2005, its fatigue analysis):
// each element's tension in each run of a condition counted by rainflow (ASTM E1049-85) and
// summed by Miner against its segment's T-N curve (analysis/fatigue_damage.hpp); each run's
// damage scaled from its analysed duration to the hours a year it stands for (its condition's
// hours over the condition's seeds), summed into the element's annual damage; a segment's
// fatigue life is its worst element's, 1 / annual damage, at least life_factor x design life
// (API RP 2SK: 3 for an inspectable component).
#pragma once

#include <span>
#include <vector>

#include "analysis/checks/check_verdict.hpp"
#include "analysis/checks/mooring_record.hpp"
#include "analysis/tn_curve.hpp"

namespace buoysim {

// One run's damage of each element over its analysed duration.
struct RunDamage {
  std::vector<double> elementDamage;  // D over the record
  double duration_s = 0.0;            // the record's span, last time - first
};

// curveOfElement[e] and breakingStrengthOfElement[e] (> 0) of the element's segment. Throws as
// tensionHistoryDamage does, and std::invalid_argument when the sizes differ from the record's
// elements or the record spans no time.
RunDamage runDamage(const MooringRecord& record, std::span<const TnCurve> curveOfElement,
                    std::span<const double> breakingStrengthOfElement);

struct FatigueRun {
  const RunDamage* damage = nullptr;
  double hoursPerYear = 0.0;  // the hours a year this run stands for (0 for a design storm)
};

struct SegmentFatigue {
  CheckResult check;          // value: life in years of the worst element; where: that element, and
                              // the run that adds the most to its annual damage
  double annualDamage = 0.0;  // of that element
};

struct FatigueAssessment {
  std::vector<double> elementAnnualDamage;
  std::vector<SegmentFatigue> segments;
  CheckResult governing;      // the segment of least margin
};

// Throws std::invalid_argument for no runs, runs of differing element counts, a
// segmentOfElement that does not match them, or a design life or factor that is not positive.
FatigueAssessment checkFatigue(std::span<const FatigueRun> runs, std::span<const int> segmentOfElement,
                               int segmentCount, double designLife_years, double lifeFactor);

}  // namespace buoysim
