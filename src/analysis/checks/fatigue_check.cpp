#include "analysis/checks/fatigue_check.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "analysis/fatigue_damage.hpp"

namespace buoysim {

RunDamage runDamage(const MooringRecord& record, std::span<const TnCurve> curveOfElement,
                    std::span<const double> breakingStrengthOfElement) {
  const std::size_t elements = record.elementTension_N.size();
  if (curveOfElement.size() != elements || breakingStrengthOfElement.size() != elements)
    throw std::invalid_argument(fmt::format("fatigue: {} curves and {} strengths for {} elements",
                                            curveOfElement.size(), breakingStrengthOfElement.size(), elements));
  if (record.time_s.size() < 2 || !(record.time_s.back() > record.time_s.front()))
    throw std::invalid_argument("fatigue: the record spans no time");
  RunDamage damage;
  damage.duration_s = record.time_s.back() - record.time_s.front();
  for (std::size_t e = 0; e < elements; ++e)
    damage.elementDamage.push_back(
        tensionHistoryDamage(record.elementTension_N[e], curveOfElement[e], breakingStrengthOfElement[e]).damage);
  return damage;
}

FatigueAssessment checkFatigue(std::span<const FatigueRun> runs, std::span<const int> segmentOfElement,
                               int segmentCount, double designLife_years, double lifeFactor) {
  if (runs.empty()) throw std::invalid_argument("fatigue: no runs");
  if (!(std::isfinite(designLife_years) && designLife_years > 0.0 && std::isfinite(lifeFactor) && lifeFactor > 0.0))
    throw std::invalid_argument(fmt::format("fatigue: design life {} years and factor {}: expected both positive",
                                            designLife_years, lifeFactor));
  const std::size_t elements = segmentOfElement.size();
  FatigueAssessment assessment;
  assessment.elementAnnualDamage.assign(elements, 0.0);
  // contribution[r][e]: what run r adds to element e's annual damage.
  std::vector<std::vector<double>> contribution(runs.size());
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const RunDamage& damage = *runs[r].damage;
    if (damage.elementDamage.size() != elements)
      throw std::invalid_argument(fmt::format("fatigue: run {} has {} elements, the line {}", r,
                                              damage.elementDamage.size(), elements));
    for (std::size_t e = 0; e < elements; ++e) {
      const double annual = annualDamage({damage.elementDamage[e], damage.duration_s, runs[r].hoursPerYear});
      contribution[r].push_back(annual);
      assessment.elementAnnualDamage[e] += annual;
    }
  }
  const double required_years = lifeFactor * designLife_years;
  for (int s = 0; s < segmentCount; ++s) {
    int worst = -1;
    for (std::size_t e = 0; e < elements; ++e)
      if (segmentOfElement[e] == s && (worst < 0 || assessment.elementAnnualDamage[e] > assessment.elementAnnualDamage[worst]))
        worst = static_cast<int>(e);
    if (worst < 0) throw std::invalid_argument(fmt::format("fatigue: segment {} has no element", s));
    const double annual = assessment.elementAnnualDamage[worst];
    const double life_years = annual > 0.0 ? 1.0 / annual : std::numeric_limits<double>::infinity();
    int dominant = 0;
    for (std::size_t r = 1; r < runs.size(); ++r)
      if (contribution[r][worst] > contribution[dominant][worst]) dominant = static_cast<int>(r);
    SegmentFatigue segment{{verdictOf(life_years, CriterionSense::AtLeast, required_years),
                            {dominant, s, worst, std::numeric_limits<double>::quiet_NaN()}},
                           annual};
    assessment.segments.push_back(segment);
    if (s == 0 || segment.check.verdict.margin < assessment.governing.verdict.margin)
      assessment.governing = segment.check;
  }
  return assessment;
}

}  // namespace buoysim
