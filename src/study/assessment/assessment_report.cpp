#include "study/assessment/assessment_report.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "report/software_version.hpp"
#include "study/assessment/assessment_figures.hpp"
#include "study/scene_parameters.hpp"

namespace buoysim::study {

namespace {

// A number as a reviewer reads it: 4 significant digits, no exponent for ordinary sizes.
std::string shown(double value) {
  if (std::isinf(value)) return value > 0 ? "unlimited" : "-unlimited";
  if (std::isnan(value)) return "-";
  if (value != 0.0 && (std::abs(value) >= 1.0e6 || std::abs(value) < 1.0e-3)) return fmt::format("{:.3e}", value);
  return fmt::format("{:.4g}", value);
}
std::string kilonewtons(double value_N) { return fmt::format("{:.2f}", value_N / 1000.0); }
std::string withUnit(double value, const std::string& unit) { return unit.empty() ? shown(value) : shown(value) + " " + unit; }
// A fatigue damage: small numbers of one column in one form.
std::string damageText(double damage) { return fmt::format("{:.3e}", damage); }
std::string plural(std::size_t count, std::string_view one, std::string_view many) {
  return fmt::format("{} {}", count, count == 1 ? one : many);
}


// Relative to the limit; against a limit of 0, the difference in the value's unit.
std::string marginText(const CriterionVerdict& verdict, const std::string& unit = "", double displayScale = 1.0) {
  if (std::isinf(verdict.margin)) return "unlimited";
  if (verdict.limit == 0.0) return withUnit(verdict.margin * displayScale, unit) + " (against 0)";
  return fmt::format("{:+.1f} %", 100.0 * verdict.margin);
}

std::string segmentName(const Assessment& assessment, int s) {
  const SegmentDef& segment = assessment.scene.scene.model.line.segments[static_cast<std::size_t>(s)];
  const std::string kind = segment.law == TensionLaw::Synthetic ? "synthetic rope" : segment.chain ? "chain" : "wire";
  return segment.name.empty() ? fmt::format("segment {} ({})", s + 1, kind)
                              : fmt::format("segment {} '{}' ({})", s + 1, segment.name, kind);
}

// "segment 2 'riser' (chain), element 7; condition 'ebb' seed 2 at 1234.5 s"
std::string whereText(const Assessment& assessment, const CheckLocation& where) {
  std::vector<std::string> parts;
  if (where.segment >= 0) {
    std::string part = segmentName(assessment, where.segment);
    if (where.element >= 0) part += fmt::format(", element {} from the buoy", where.element + 1);
    parts.push_back(part);
  }
  if (where.run >= 0) {
    const AssessmentRun& run = assessment.runs[static_cast<std::size_t>(where.run)];
    const AssessmentCase& entry = assessment.cases[run.caseIndex];
    std::string part = fmt::format("{} '{}', seed {}", entry.designStorm ? "design storm" : "condition", entry.name,
                                   run.seedNumber);
    if (!std::isnan(where.time_s)) part += fmt::format(", at t = {:.1f} s", where.time_s);
    parts.push_back(part);
  }
  if (parts.empty()) return "no run (it never occurs)";
  std::string text;
  for (const std::string& part : parts) text += (text.empty() ? "" : "; ") + part;
  return text;
}

std::string checkValue(const AssessmentCheck& check, const CheckResult& result) {
  return withUnit(result.verdict.value * check.displayScale, check.unit);
}

// The first run of each case: its scene's sea, current and wind are the case's.
const AssessmentRun& firstRunOf(const Assessment& assessment, std::size_t caseIndex) {
  for (const AssessmentRun& run : assessment.runs)
    if (run.caseIndex == caseIndex) return run;
  throw std::logic_error("a case without runs");
}

void addCheckSections(ReportDocument& document, const Assessment& assessment, const std::vector<AssessmentCheck>& checks,
                      const std::filesystem::path& figureDirectory) {
  ReportSection& section = document.addSection("The checks");
  for (const AssessmentCheck& check : checks) {
    section.subheading(check.title);
    const CheckResult& governing = check.governing;
    section.paragraph(fmt::format("Criterion: {}. Source: {}. The governing value is {} against {}, a margin of {}: "
                                  "the check {}. Where: {}.",
                                  check.criterion, check.source, checkValue(check, governing),
                                  withUnit(governing.verdict.limit * check.displayScale, check.unit),
                                  marginText(governing.verdict, check.unit, check.displayScale),
                                  governing.verdict.pass ? "passes" : "fails",
                                  whereText(assessment, governing.where)));
    section.figure(assessmentCheckFigure(assessment, check, figureDirectory));
    if (check.key == "line_safety") {
      ReportTable table{"Line safety factor per segment",
                        {{"Segment", "", false},
                         {"Strength", "kN", true},
                         {"Largest tension", "kN", true},
                         {"Factor", "", true},
                         {"Margin", "", true},
                         {"Verdict", "", false},
                         {"Where", "", false}},
                        {}};
      const bool proof = assessment.checks.line_safety->against == StrengthReference::ProofLoad;
      for (const CheckResult& segment : check.segments) {
        const SegmentDef& def = assessment.scene.scene.model.line.segments[static_cast<std::size_t>(segment.where.segment)];
        const double strength_N = proof ? *def.proof_load_N : def.breaking_strength_N;
        const double tension_N = strength_N / segment.verdict.value;
        table.rows.push_back({segmentName(assessment, segment.where.segment), kilonewtons(strength_N),
                              std::isinf(segment.verdict.value) ? "0" : kilonewtons(tension_N),
                              shown(segment.verdict.value), marginText(segment.verdict),
                              segment.verdict.pass ? "pass" : "FAIL", whereText(assessment, segment.where)});
      }
      section.table(std::move(table));
    }
    if (check.key == "reserve_buoyancy") {
      ReportTable table{"Reserve buoyancy: its two criteria",
                        {{"Criterion", "", false}, {"Value", "", true}, {"Limit", "", true}, {"Verdict", "", false},
                         {"Where", "", false}},
                        {}};
      const CheckResult& freeboard = check.parts[0];
      const CheckResult& awash = check.parts[1];
      table.rows.push_back({"least freeboard", withUnit(freeboard.verdict.value, "m"),
                            withUnit(freeboard.verdict.limit, "m"), freeboard.verdict.pass ? "pass" : "FAIL",
                            whereText(assessment, freeboard.where)});
      table.rows.push_back({"time with the top awash", withUnit(100.0 * awash.verdict.value, "%"),
                            withUnit(100.0 * awash.verdict.limit, "%"), awash.verdict.pass ? "pass" : "FAIL",
                            whereText(assessment, awash.where)});
      section.table(std::move(table));
    }
  }
}

void addFatigueSection(ReportDocument& document, const Assessment& assessment, const AssessmentRuns& runs,
                       const AssessmentCheck& check) {
  ReportSection& section = document.addSection("Fatigue");
  section.paragraph(fmt::format(
      "Each element's tension in each run is counted by rainflow (ASTM E1049-85) and summed by Miner's rule against "
      "its segment's T-N curve (API RP 2SK), then scaled from the run's analysed duration to the hours a year its "
      "condition lasts, shared between the condition's seeds. Design storms add nothing to the annual damage. A "
      "segment's life is that of its most damaged element; it must be at least {} years.",
      shown(check.governing.verdict.limit)));
  ReportTable table{"Fatigue life per segment",
                    {{"Segment", "", false},
                     {"T-N curve", "", false},
                     {"Annual damage", "1/year", true},
                     {"Fatigue life", "years", true},
                     {"Required", "years", true},
                     {"Verdict", "", false},
                     {"Largest contribution", "", false}},
                    {}};
  for (std::size_t s = 0; s < check.segments.size(); ++s) {
    const CheckResult& segment = check.segments[s];
    const SegmentDef& def = assessment.scene.scene.model.line.segments[s];
    const TnCurveDef& curve = *def.tn_curve;
    const std::string curveText =
        curve.standard.empty() ? fmt::format("M = {:g}, K = {:g}", curve.slope_M, curve.constant_K) : curve.standard;
    table.rows.push_back({segmentName(assessment, static_cast<int>(s)), curveText, damageText(check.segmentAnnualDamage[s]),
                          shown(segment.verdict.value), shown(segment.verdict.limit),
                          segment.verdict.pass ? "pass" : "FAIL", whereText(assessment, segment.where)});
  }
  section.table(std::move(table));

  // The annual damage each condition adds to each segment's most damaged element.
  ReportTable perCondition{"Annual fatigue damage per condition, at each segment's most damaged element",
                           {{"Condition", "", false}, {"Hours a year", "h", true}},
                           {}};
  for (std::size_t s = 0; s < check.segments.size(); ++s)
    perCondition.columns.push_back({segmentName(assessment, static_cast<int>(s)), "1/year", true});
  for (std::size_t c = 0; c < assessment.cases.size(); ++c) {
    const AssessmentCase& entry = assessment.cases[c];
    if (entry.designStorm) continue;
    std::vector<std::string> row{entry.name, shown(entry.hoursPerYear)};
    for (std::size_t s = 0; s < check.segments.size(); ++s) {
      const int element = check.segments[s].where.element;
      double annual = 0.0;
      for (std::size_t r = 0; r < assessment.runs.size(); ++r) {
        if (assessment.runs[r].caseIndex != c) continue;
        const RunDamage& damage = runs.runs[r].damage;
        annual += damage.elementDamage[static_cast<std::size_t>(element)] * 3600.0 * (entry.hoursPerYear / entry.seeds) /
                  damage.duration_s;
      }
      row.push_back(damageText(annual));
    }
    perCondition.rows.push_back(std::move(row));
  }
  section.table(std::move(perCondition));
}

void addConditionSections(ReportDocument& document, const Assessment& assessment, const AssessmentRuns& runs,
                          const std::optional<AssessmentVideo>& video) {
  ReportSection& section = document.addSection("The site's conditions and design storms");
  section.paragraph("Each condition and design storm is a run of the scene with its sea, current and wind; a sea drawn "
                    "at random is run once per seed. Directions are where the waves, the current and the wind go to, "
                    "clockwise from north.");
  ReportTable conditions{"Conditions and design storms",
                         {{"Name", "", false},
                          {"Kind", "", false},
                          {"Significant wave height", "m", true},
                          {"Peak period", "s", true},
                          {"Wave direction", "deg", true},
                          {"Current", "m/s", true},
                          {"Current direction", "deg", true},
                          {"Wind", "m/s", true},
                          {"Probability", "", true},
                          {"Hours a year", "h", true},
                          {"Return period", "years", true},
                          {"Seeds", "", true}},
                         {}};
  for (std::size_t c = 0; c < assessment.cases.size(); ++c) {
    const AssessmentCase& entry = assessment.cases[c];
    const ModelDef& model = firstRunOf(assessment, c).scene.model;
    conditions.rows.push_back({entry.name, entry.designStorm ? "design storm" : "condition", shown(model.waves.height_m),
                               shown(model.waves.period_s), shown(model.waves.direction_deg),
                               shown(model.current.speed_m_s), shown(model.current.direction_deg),
                               shown(model.wind.speed_m_s), entry.designStorm ? "" : shown(entry.probability),
                               entry.designStorm ? "" : shown(entry.hoursPerYear),
                               entry.designStorm ? shown(entry.returnPeriod_years) : "", fmt::format("{}", entry.seeds)});
  }
  section.table(std::move(conditions));
  if (video) section.video(reportVideoFromFile(video->mp4, video->duration_s, video->caption));

  ReportTable statistics{"Statistics per run, over its analysis window",
                         {{"Run", "", false},
                          {"Top tension, mean", "kN", true},
                          {"Top tension, largest", "kN", true},
                          {"Top tension, standard deviation", "kN", true},
                          {"Anchor tension, largest", "kN", true},
                          {"Largest offset", "m", true},
                          {"Least freeboard", "m", true},
                          {"Time awash", "%", true}},
                         {}};
  for (std::size_t r = 0; r < assessment.runs.size(); ++r) {
    const AssessedRun& run = runs.runs[r];
    statistics.rows.push_back({assessment.runs[r].id, kilonewtons(run.topMean_N), kilonewtons(run.topMax_N),
                               kilonewtons(run.topStd_N), kilonewtons(run.anchorMax_N), shown(run.buoy.maxOffset_m),
                               shown(run.buoy.leastFreeboard_m), shown(100.0 * run.buoy.awashShare)});
  }
  section.table(std::move(statistics));
}

void addSceneSection(ReportDocument& document, const Assessment& assessment) {
  ReportSection& section = document.addSection("The scene's parameters");
  section.paragraph(fmt::format("The scene '{}' as the runs start from it, before each condition's sea, current and "
                                "wind: every parameter with its unit and where its value came from (the scene file's "
                                "line and column, or the default).",
                                assessment.scene.scene.name));
  ReportTable table{"Scene parameters", {{"Parameter", "", false}, {"Value", "", false}, {"Unit", "", false},
                                         {"From", "", false}},
                    {}};
  for (const ParameterRow& row : sceneParameters(assessment.scene))
    table.rows.push_back({row.keyPath, row.value, row.unit == "-" ? "" : row.unit, row.origin});
  section.table(std::move(table));
}

}  // namespace

ReportDocument assessmentReport(const Assessment& assessment, const AssessmentRuns& runs,
                                const std::vector<AssessmentCheck>& checks, const std::filesystem::path& figureDirectory,
                                const std::optional<AssessmentVideo>& video) {
  ReportDocument document;
  document.title = fmt::format("Design assessment: {}", assessment.name);
  std::size_t failed = 0;
  for (const AssessmentCheck& check : checks) failed += check.governing.verdict.pass ? 0 : 1;
  std::size_t conditions = 0;
  for (const AssessmentCase& entry : assessment.cases) conditions += entry.designStorm ? 0 : 1;
  document.summary = fmt::format(
      "The mooring of scene '{}' over {} and {} ({}), for a design life of {} years: {}.", assessment.scene.scene.name,
      plural(conditions, "site condition", "site conditions"),
      plural(assessment.cases.size() - conditions, "design storm", "design storms"),
      plural(assessment.runs.size(), "run", "runs"), shown(assessment.designLife_years),
      failed == 0 ? fmt::format("all {} checks pass", checks.size())
                  : fmt::format("{} of {} checks fail", failed, checks.size()));
  if (!assessment.description.empty()) document.summary += " " + assessment.description;
  for (const AssessmentCheck& check : checks) {
    document.verdicts.push_back({check.title, check.criterion, checkValue(check, check.governing),
                                 marginText(check.governing.verdict, check.unit, check.displayScale),
                                 check.governing.verdict.pass,
                                 whereText(assessment, check.governing.where)});
  }
  addCheckSections(document, assessment, checks, figureDirectory);
  for (const AssessmentCheck& check : checks)
    if (check.key == "fatigue") addFatigueSection(document, assessment, runs, check);
  addConditionSections(document, assessment, runs, video);
  addSceneSection(document, assessment);
  document.softwareVersion = std::string(buoysimVersion());
  document.inputs.push_back(reportInputOf("Assessment file", assessment.path, assessment.path));
  document.inputs.push_back(reportInputOf("Scene file", assessment.scenePath, assessment.scenePath));
  return document;
}

nlohmann::json assessmentJson(const Assessment& assessment, const std::vector<AssessmentCheck>& checks) {
  nlohmann::json entries = nlohmann::json::array();
  const auto number = [](double value) -> nlohmann::json {
    if (std::isfinite(value)) return value;
    return std::isnan(value) ? nlohmann::json(nullptr) : nlohmann::json(value > 0 ? "inf" : "-inf");
  };
  for (const AssessmentCheck& check : checks) {
    const CheckResult& governing = check.governing;
    nlohmann::json where = {{"segment", governing.where.segment >= 0 ? nlohmann::json(governing.where.segment) : nullptr},
                            {"element", governing.where.element >= 0 ? nlohmann::json(governing.where.element) : nullptr},
                            {"time_s", number(governing.where.time_s)}};
    if (governing.where.run >= 0) {
      const AssessmentRun& run = assessment.runs[static_cast<std::size_t>(governing.where.run)];
      where["run"] = run.id;
      where["case"] = assessment.cases[run.caseIndex].name;
      where["seed"] = run.seedNumber;
    }
    entries.push_back({{"check", check.key},
                       {"title", check.title},
                       {"criterion", check.criterion},
                       {"pass", governing.verdict.pass},
                       {"value", number(governing.verdict.value)},
                       {"limit", governing.verdict.limit},
                       {"unit", check.unit},
                       {"margin", number(governing.verdict.margin)},
                       {"where", where}});
  }
  return {{"assessment", assessment.name},
          {"scene", assessment.scene.scene.name},
          {"design_life_years", assessment.designLife_years},
          {"runs", assessment.runs.size()},
          {"checks", entries}};
}

}  // namespace buoysim::study
