#include "study/assessment/assessment_verdicts.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "analysis/fatigue_damage.hpp"

namespace buoysim::study {

namespace {

std::vector<std::vector<SegmentTensionExtreme>> segmentExtremesOf(const AssessmentRuns& runs) {
  std::vector<std::vector<SegmentTensionExtreme>> extremes;
  for (const AssessedRun& run : runs.runs) extremes.push_back(run.segments);
  return extremes;
}

template <class Summary, class Member>
std::vector<Summary> summariesOf(const AssessmentRuns& runs, Member member) {
  std::vector<Summary> summaries;
  for (const AssessedRun& run : runs.runs) summaries.push_back(run.*member);
  return summaries;
}

template <class Summary>
std::vector<double> perRunOf(const std::vector<Summary>& summaries, double Summary::*member) {
  std::vector<double> values;
  for (const Summary& summary : summaries) values.push_back(summary.*member);
  return values;
}

AssessmentCheck lineSafety(const Assessment& assessment, const AssessmentRuns& runs, const LineSafetyCheckDef& def) {
  const bool proof = def.against == StrengthReference::ProofLoad;
  std::vector<double> strength_N;
  for (const SegmentDef& segment : assessment.scene.scene.model.line.segments)
    strength_N.push_back(proof ? *segment.proof_load_N : segment.breaking_strength_N);
  const bool mpm = def.statistic == TensionStatistic::MostProbableMaximum;
  const LineSafety safety =
      checkLineSafety(segmentExtremesOf(runs), strength_N, def.minimum_factor,
                      mpm ? LineTensionStatistic::MostProbableMaximum : LineTensionStatistic::Max);
  AssessmentCheck check;
  check.key = "line_safety";
  check.title = "Line safety factor";
  check.criterion = fmt::format("{} / {} tension of each segment >= {:g}", proof ? "proof load" : "breaking strength",
                                mpm ? "most probable maximum" : "maximum", def.minimum_factor);
  check.source = "IALA Guideline G1066 and IALA's CALMAR (chain: 5 on the proof load)";
  check.governing = safety.governing;
  check.segments = safety.segments;
  for (const AssessedRun& run : runs.runs) {
    const std::vector<std::vector<SegmentTensionExtreme>> one{run.segments};
    const LineTensionStatistic statistic = mpm ? LineTensionStatistic::MostProbableMaximum : LineTensionStatistic::Max;
    check.perRun.push_back(checkLineSafety(one, strength_N, def.minimum_factor, statistic).governing.verdict.value);
  }
  return check;
}

AssessmentCheck fatigue(const Assessment& assessment, const AssessmentRuns& runs, const FatigueCheckDef& def) {
  std::vector<FatigueRun> fatigueRuns;
  for (std::size_t r = 0; r < runs.runs.size(); ++r) {
    const AssessmentCase& entry = assessment.cases[assessment.runs[r].caseIndex];
    // A design storm stands for no hours of the site's year; a condition's seeds share its hours.
    const double hours = entry.designStorm ? 0.0 : entry.hoursPerYear / entry.seeds;
    fatigueRuns.push_back({&runs.runs[r].damage, hours});
  }
  const std::vector<int>& segmentOf = runs.runs.front().segmentOfElement;
  const int segments = static_cast<int>(assessment.scene.scene.model.line.segments.size());
  const FatigueAssessment fatigue = checkFatigue(fatigueRuns, segmentOf, segments, assessment.designLife_years,
                                                 def.life_factor);
  AssessmentCheck check;
  check.key = "fatigue";
  check.title = "Fatigue life";
  check.criterion = fmt::format("fatigue life of each segment >= {:g} x the design life of {:g} years",
                                def.life_factor, assessment.designLife_years);
  check.source = "API RP 2SK 3rd ed. (2005): T-N curves, Miner's rule, a factor of 3";
  check.unit = "years";
  check.governing = fatigue.governing;
  for (const SegmentFatigue& segment : fatigue.segments) {
    check.segments.push_back(segment.check);
    check.segmentAnnualDamage.push_back(segment.annualDamage);
  }
  const std::size_t element = static_cast<std::size_t>(fatigue.governing.where.element);
  for (const FatigueRun& run : fatigueRuns)
    check.perRun.push_back(annualDamage({run.damage->elementDamage[element], run.damage->duration_s, run.hoursPerYear}));
  return check;
}

AssessmentCheck single(std::string key, std::string title, std::string criterion, std::string source, std::string unit,
                       const CheckResult& result, std::vector<double> perRun, double displayScale = 1.0) {
  AssessmentCheck check;
  check.key = std::move(key);
  check.title = std::move(title);
  check.criterion = std::move(criterion);
  check.source = std::move(source);
  check.unit = std::move(unit);
  check.displayScale = displayScale;
  check.governing = result;
  check.perRun = std::move(perRun);
  return check;
}

}  // namespace

std::vector<AssessmentCheck> assessmentChecks(const Assessment& assessment, const AssessmentRuns& runs) {
  if (runs.runs.empty()) throw std::invalid_argument("assessment: no runs");
  for (std::size_t r = 0; r < runs.runs.size(); ++r)
    if (runs.runs[r].status != RunStatus::Completed)
      throw std::invalid_argument(fmt::format("assessment: run {} did not complete ({})", assessment.runs[r].id,
                                              runs.runs[r].failure));
  const ChecksDef& checks = assessment.checks;
  std::vector<AssessmentCheck> result;
  if (checks.line_safety) result.push_back(lineSafety(assessment, runs, *checks.line_safety));
  const std::vector<AnchorLoadSummary> anchors = summariesOf<AnchorLoadSummary>(runs, &AssessedRun::anchor);
  const std::vector<BuoySummary> buoys = summariesOf<BuoySummary>(runs, &AssessedRun::buoy);
  if (const auto& def = checks.sinker_holding)
    result.push_back(single("sinker_holding", "Sinker holding",
                            fmt::format("friction x (submerged weight - upward pull) / horizontal pull >= {:g}",
                                        def->minimum_factor),
                            "IALA Guideline G1066 (1.5 with the seabed's friction)", "",
                            checkSinkerHolding(anchors, def->minimum_factor),
                            perRunOf(anchors, &AnchorLoadSummary::leastHolding)));
  if (const auto& def = checks.anchor_uplift)
    result.push_back(single("anchor_uplift", "Uplift at the anchor",
                            fmt::format("share of the time the pull on the anchor points up by more than {:g} deg <= "
                                        "{:g} %",
                                        def->tolerance_deg, 100.0 * def->maximum_share),
                            "API RP 2SK 3rd ed. (2005): no uplift of a drag anchor", "% of the time",
                            checkAnchorUplift(anchors, def->maximum_share),
                            perRunOf(anchors, &AnchorLoadSummary::upliftShare), 100.0));
  if (const auto& def = checks.chain_on_seabed)
    result.push_back(single("chain_on_seabed", "Chain on the seabed at the anchor",
                            fmt::format("line grounded next to the anchor under the largest pull >= {:g} m",
                                        def->minimum_length_m),
                            "IALA Guideline G1066 (the sinker pulled along the bed)", "m",
                            checkChainOnSeabed(anchors, def->minimum_length_m),
                            perRunOf(anchors, &AnchorLoadSummary::groundedAtMaxHorizontal_m)));
  if (const auto& def = checks.reserve_buoyancy) {
    const ReserveBuoyancy reserve = checkReserveBuoyancy(buoys, def->minimum_freeboard_m, def->maximum_awash_share);
    AssessmentCheck check = single(
        "reserve_buoyancy", "Reserve buoyancy",
        fmt::format("least freeboard >= {:g} m and the top awash <= {:g} % of the time", def->minimum_freeboard_m,
                    100.0 * def->maximum_awash_share),
        "the buoy's top must stay above the water", "m", reserve.freeboard,
        perRunOf(buoys, &BuoySummary::leastFreeboard_m));
    check.parts = {reserve.freeboard, reserve.awash};
    check.governing = reserve.governing;
    if (reserve.governing.verdict.sense == CriterionSense::AtMost) {  // the time awash governs
      check.unit = "% of the time";
      check.displayScale = 100.0;
      check.perRun = perRunOf(buoys, &BuoySummary::awashShare);
    }
    result.push_back(std::move(check));
  }
  if (const auto& def = checks.watch_circle)
    result.push_back(single("watch_circle", "Watch circle",
                            fmt::format("largest distance of the buoy from its anchor <= {:g} m", def->allowed_radius_m),
                            "the site's allowed radius", "m", checkWatchCircle(buoys, def->allowed_radius_m),
                            perRunOf(buoys, &BuoySummary::maxOffset_m)));
  if (const auto& def = checks.light_tilt) {
    const double allowed_deg = def->allowed_tilt_deg > 0.0
                                   ? def->allowed_tilt_deg
                                   : assessment.scene.scene.model.buoy.light.vertical_divergence_deg;
    result.push_back(single("light_tilt", "Tilt of the light",
                            fmt::format("largest tilt of the spar <= {:g} deg{}", allowed_deg,
                                        def->allowed_tilt_deg > 0.0 ? "" : " (the light's vertical divergence)"),
                            "the beam must still reach the horizon", "deg", checkLightTilt(buoys, allowed_deg),
                            perRunOf(buoys, &BuoySummary::maxTilt_deg)));
  }
  if (checks.fatigue) result.push_back(fatigue(assessment, runs, *checks.fatigue));
  return result;
}

}  // namespace buoysim::study
