#include "study/assessment/assessment_file.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "analysis/fatigue_damage.hpp"
#include "scene/data_table_file.hpp"
#include "scene/read_log.hpp"
#include "scene/scalar_parse.hpp"
#include "scene/scene_overrides.hpp"
#include "scene/scene_validation.hpp"
#include "scene/suggest.hpp"
#include "scene/tree_reader.hpp"
#include "scene/wave_table_file.hpp"
#include "scene/yaml_file.hpp"

namespace buoysim::study {

std::optional<std::string> parseLeaf(const YAML::Node& node, SceneYaml& value) {
  if (!node.IsMap()) return fmt::format("expected a mapping of the scene's keys, found {}", describeNode(node));
  value.node = node;
  return std::nullopt;
}

std::string parameterText(const SceneYaml& value) {
  YAML::Emitter emitter;
  emitter << YAML::Flow << value.node;
  return emitter.c_str();
}

std::string assessmentUnitOf(std::string_view key) {
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 18> kUnits{{
      {"name", ""}, {"description", ""}, {"scene", ""}, {"set", ""}, {"waves", ""}, {"current", ""}, {"wind", ""},
      {"against", ""}, {"statistic", ""}, {"probability", "-"}, {"hours_per_year", "h"},
      {"design_life_years", "years"}, {"return_period_years", "years"}, {"seeds", "count"},
      {"minimum_factor", "-"}, {"maximum_share", "-"}, {"maximum_awash_share", "-"}, {"life_factor", "-"}}};
  for (const auto& [known, unit] : kUnits)
    if (known == key) return std::string(unit);
  return std::string(unitOfKey(key).value_or("?"));  // the suffixes: _m, _deg
}

namespace {

// A leap year's hours: the most a condition can last in a year.
constexpr double kMaxHoursPerYear = 8784.0;

// Problems found after reading, each at the key path the reader placed.
class AssessmentIssues {
 public:
  AssessmentIssues(const std::string& path, ReadLog& log) : path_(path), log_(log) {}

  void at(const std::string& keyPath, const std::string& message) {
    if (log_.failedAt(keyPath)) return;  // already refused as written
    log_.error(log_.locate(keyPath, path_), fmt::format("{}: {}", keyPath, message));
  }
  void positive(const std::string& keyPath, double value) {
    if (!(std::isfinite(value) && value > 0.0)) at(keyPath, fmt::format("expected a value > 0, found {}", value));
  }
  void share(const std::string& keyPath, double value) {
    if (!(std::isfinite(value) && value >= 0.0 && value <= 1.0))
      at(keyPath, fmt::format("expected a share of time from 0 to 1, found {}", value));
  }

 private:
  const std::string& path_;
  ReadLog& log_;
};

// A case's name names its runs' folders: one path component, portable characters.
bool portableName(const std::string& name) {
  return !name.empty() && name.front() != '.' && std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-' || c == '.';
  });
}

// The probability of occurrence of condition i, or nothing (logged) when it is not given once.
std::optional<double> probabilityOf(const ConditionDef& condition, const std::string& where, AssessmentIssues& issues) {
  if (condition.probability.has_value() == condition.hours_per_year.has_value()) {
    issues.at(where, "give either probability or hours_per_year");
    return std::nullopt;
  }
  if (condition.probability) {
    const double p = *condition.probability;
    if (std::isfinite(p) && p >= 0.0 && p <= 1.0) return p;
    issues.at(where + ".probability", fmt::format("expected a probability from 0 to 1, found {}", p));
    return std::nullopt;
  }
  const double hours = *condition.hours_per_year;
  if (std::isfinite(hours) && hours >= 0.0 && hours <= kMaxHoursPerYear) return hours / kHoursPerYear;
  issues.at(where + ".hours_per_year", fmt::format("expected hours from 0 to {} a year, found {}", kMaxHoursPerYear, hours));
  return std::nullopt;
}

// written: the number of keys the file's `checks` holds (an unknown one is refused by the reader).
void validateChecks(const ChecksDef& checks, std::size_t written, AssessmentIssues& issues) {
  if (written == 0) issues.at("checks", fmt::format("expected at least one check: {}", joinWords(keysOf<ChecksDef>())));
  if (checks.line_safety) issues.positive("checks.line_safety.minimum_factor", checks.line_safety->minimum_factor);
  if (checks.sinker_holding)
    issues.positive("checks.sinker_holding.minimum_factor", checks.sinker_holding->minimum_factor);
  if (checks.anchor_uplift) {
    issues.share("checks.anchor_uplift.maximum_share", checks.anchor_uplift->maximum_share);
    const double tolerance_deg = checks.anchor_uplift->tolerance_deg;
    if (!(std::isfinite(tolerance_deg) && tolerance_deg >= 0.0 && tolerance_deg < 90.0))
      issues.at("checks.anchor_uplift.tolerance_deg",
                fmt::format("expected an angle from 0 to below 90, found {}", tolerance_deg));
  }
  if (checks.chain_on_seabed && !(std::isfinite(checks.chain_on_seabed->minimum_length_m) &&
                                  checks.chain_on_seabed->minimum_length_m >= 0.0))
    issues.at("checks.chain_on_seabed.minimum_length_m",
              fmt::format("expected a length >= 0, found {}", checks.chain_on_seabed->minimum_length_m));
  if (checks.reserve_buoyancy) {
    if (!std::isfinite(checks.reserve_buoyancy->minimum_freeboard_m))
      issues.at("checks.reserve_buoyancy.minimum_freeboard_m", "expected a finite length");
    issues.share("checks.reserve_buoyancy.maximum_awash_share", checks.reserve_buoyancy->maximum_awash_share);
  }
  if (checks.watch_circle) issues.positive("checks.watch_circle.allowed_radius_m", checks.watch_circle->allowed_radius_m);
  if (checks.light_tilt && !(std::isfinite(checks.light_tilt->allowed_tilt_deg) &&
                             checks.light_tilt->allowed_tilt_deg >= 0.0 && checks.light_tilt->allowed_tilt_deg < 90.0))
    issues.at("checks.light_tilt.allowed_tilt_deg",
              fmt::format("expected 0 (the light's vertical divergence) or an angle below 90, found {}",
                          checks.light_tilt->allowed_tilt_deg));
  if (checks.fatigue) issues.positive("checks.fatigue.life_factor", checks.fatigue->life_factor);
}

// The keys of the file as read, checked on their own (before the scene is read).
std::vector<AssessmentCase> validateDef(const AssessmentDef& def, const YAML::Node& root, AssessmentIssues& issues) {
  issues.positive("design_life_years", def.design_life_years);
  std::vector<AssessmentCase> cases;
  std::set<std::string> names;
  const auto checkName = [&](const std::string& name, const std::string& where) {
    if (!portableName(name))
      issues.at(where + ".name", fmt::format("expected a name of letters, digits, '_', '-' and '.' not starting with "
                                             "'.' (it names the runs' folders), found '{}'",
                                             name));
    else if (!names.insert(name).second)
      issues.at(where + ".name", fmt::format("a second case named '{}': each condition and storm needs its own name", name));
  };
  if (def.conditions.empty()) issues.at("conditions", "expected at least one condition");
  double total = 0.0;
  bool allKnown = true;
  for (std::size_t i = 0; i < def.conditions.size(); ++i) {
    const ConditionDef& condition = def.conditions[i];
    const std::string where = childIndex("conditions", i);
    checkName(condition.name, where);
    if (condition.seeds < 1) issues.at(where + ".seeds", fmt::format("expected at least 1 seed, found {}", condition.seeds));
    const std::optional<double> probability = probabilityOf(condition, where, issues);
    allKnown = allKnown && probability.has_value();
    total += probability.value_or(0.0);
    AssessmentCase entry{condition.name, false, probability.value_or(0.0), probability.value_or(0.0) * kHoursPerYear,
                         0.0, condition.seeds};
    if (condition.hours_per_year) entry.hoursPerYear = *condition.hours_per_year;
    cases.push_back(std::move(entry));
  }
  if (allKnown && !def.conditions.empty() && !(std::abs(total - 1.0) <= kProbabilityTolerance))
    issues.at("conditions", fmt::format("the conditions' probabilities sum to {:.9g} (hours_per_year counted as "
                                        "h / {} h), expected 1 within {:g}",
                                        total, kHoursPerYear, kProbabilityTolerance));
  for (std::size_t i = 0; i < def.design_storms.size(); ++i) {
    const DesignStormDef& storm = def.design_storms[i];
    const std::string where = childIndex("design_storms", i);
    checkName(storm.name, where);
    issues.positive(where + ".return_period_years", storm.return_period_years);
    if (storm.seeds < 1) issues.at(where + ".seeds", fmt::format("expected at least 1 seed, found {}", storm.seeds));
    cases.push_back({storm.name, true, 0.0, 0.0, storm.return_period_years, storm.seeds});
  }
  const YAML::Node checks = root["checks"];
  validateChecks(def.checks, checks && checks.IsMap() ? checks.size() : 0, issues);
  return cases;
}

std::string resolveAgainst(const std::string& filePath, const std::string& given) {
  const std::filesystem::path relative(given);
  if (relative.is_absolute()) return relative.string();
  return (std::filesystem::path(filePath).parent_path() / relative).lexically_normal().string();
}

// The scene's sections a case sets, with the key each stands for.
struct CaseSections {
  const std::optional<SceneYaml>* waves;
  const std::optional<SceneYaml>* current;
  const std::optional<SceneYaml>* wind;
};

// What a segment lacks for the checks, at the segment in the scene file.
void requireSegmentInputs(const Assessment& assessment, ReadLog& log) {
  const std::vector<SegmentDef>& segments = assessment.scene.scene.model.line.segments;
  const auto located = [&](const std::string& keyPath) {
    const auto found = assessment.scene.origins.find(keyPath);
    return found == assessment.scene.origins.end() ? SourceLocation{assessment.scenePath} : found->second;
  };
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const SegmentDef& segment = segments[s];
    const std::string where = childIndex("line.segments", s);
    const bool linear = segment.law == TensionLaw::Linear;
    const std::string kind = segment.law == TensionLaw::Synthetic ? "synthetic rope" : segment.chain ? "chain" : "wire";
    const std::string named = segment.name.empty() ? kind : fmt::format("{} '{}'", kind, segment.name);
    const bool strengthGiven = !linear || assessment.scene.origins.contains(where + ".breaking_strength_N");
    const auto lack = [&](std::string_view check, std::string_view key, std::string_view what) {
      log.error(located(where), fmt::format("{} ({}): the {} check needs {} ({}); the assessment '{}' names it",
                                            where, named, check, key, what, assessment.name));
    };
    if (const auto& line = assessment.checks.line_safety) {
      if (line->against == StrengthReference::ProofLoad && !segment.proof_load_N)
        lack("line safety", "proof_load_N", "the proof load the tension is compared with");
      if (line->against == StrengthReference::BreakingStrength && !strengthGiven)
        lack("line safety", "breaking_strength_N", "the breaking strength the tension is compared with");
    }
    if (assessment.checks.fatigue) {
      if (!segment.tn_curve) lack("fatigue", "tn_curve", "a standard curve's name or {M, K}");
      if (!strengthGiven) lack("fatigue", "breaking_strength_N", "the T-N curve's ranges are over it");
    }
  }
}

// What the scene as a whole lacks for the checks, at the check in the assessment file.
void requireSceneInputs(const Assessment& assessment, AssessmentIssues& issues) {
  const ModelDef& model = assessment.scene.scene.model;
  const bool buoy = model.top.type == TopType::Buoy;
  if (assessment.checks.sinker_holding && model.anchor.type != AnchorType::Sinker)
    issues.at("checks.sinker_holding", "the scene's anchor is a fixed point: the sinker holding check needs "
                                       "anchor.type: sinker");
  if (assessment.checks.reserve_buoyancy && !buoy)
    issues.at("checks.reserve_buoyancy", "the scene's top is prescribed: there is no buoy whose freeboard to check");
  if (assessment.checks.watch_circle && !buoy)
    issues.at("checks.watch_circle", "the scene's top is prescribed: there is no buoy whose offset to check");
  if (assessment.checks.light_tilt && !(buoy && model.buoy.model == BuoyModelType::Spar))
    issues.at("checks.light_tilt", "the light's tilt is checked on a spar (buoy.model: spar); the scene's buoy does "
                                   "not tilt");
}

}  // namespace

Assessment loadAssessment(const std::string& path, const std::vector<std::string>& sceneOverrides) {
  const NodeSource source = NodeSource::file(path);
  const YAML::Node root = readYamlFile(path, kAssessmentFile);
  ReadLog log;
  AssessmentDef def;
  TreeReader(source, log).read(root, root.Mark(), def, "");
  AssessmentIssues issues(path, log);
  Assessment assessment;
  assessment.def = def;
  assessment.origins = log.origins();
  assessment.path = path;
  assessment.name = def.name;
  assessment.description = def.description;
  assessment.designLife_years = def.design_life_years;
  assessment.checks = def.checks;
  assessment.cases = validateDef(def, root, issues);
  if (!log.empty()) throw SceneError(log.sortedDiagnostics());

  assessment.scenePath = resolveAgainst(path, def.scene);
  if (!std::filesystem::is_regular_file(assessment.scenePath))
    failWith(log.locate("scene", path), fmt::format("scene: no scene file at '{}'", assessment.scenePath));
  assessment.scene = loadSceneDetailed(assessment.scenePath, sceneOverrides);
  requireSceneInputs(assessment, issues);
  requireSegmentInputs(assessment, log);

  std::vector<CaseSections> sections;
  for (const ConditionDef& condition : def.conditions) sections.push_back({&condition.waves, &condition.current, &condition.wind});
  for (const DesignStormDef& storm : def.design_storms) sections.push_back({&storm.waves, &storm.current, &storm.wind});
  for (std::size_t c = 0; c < assessment.cases.size(); ++c) {
    const AssessmentCase& entry = assessment.cases[c];
    const std::string where = entry.designStorm ? childIndex("design_storms", c - def.conditions.size())
                                                : childIndex("conditions", c);
    // Each case's overrides in a log of their own: the same scene key placed by two cases
    // must point at the case whose scene it is.
    ReadLog caseLog;
    SceneDef scene = assessment.scene.scene;
    if (def.set) {
      for (const auto& pair : def.set->node) {
        if (pair.first.IsScalar())
          applyOverrideNode(pair.first.Scalar(), pair.first.Mark(), pair.second, path, scene, caseLog);
        else
          caseLog.error(source.at(pair.first.Mark()), fmt::format("set: expected a key path, found {}",
                                                                  describeNode(pair.first)));
      }
    }
    const CaseSections& given = sections[c];
    const std::pair<std::string_view, const std::optional<SceneYaml>*> named[] = {
        {"waves", given.waves}, {"current", given.current}, {"wind", given.wind}};
    for (const auto& [key, section] : named) {
      if (*section)
        applyOverrideNode(key, (*section)->node.Mark(), (*section)->node, path, scene, caseLog);
    }
    readWaveTableFile(scene, assessment.scenePath, caseLog);
    const bool drawn = scene.model.waves.type == WaveType::Jonswap || scene.model.waves.type == WaveType::Spectrum;
    if (entry.seeds > 1 && !drawn)
      issues.at(where + ".seeds", fmt::format("{} seeds need a sea drawn at random (waves.type jonswap or spectrum); "
                                              "this case's sea is '{}'",
                                              entry.seeds, sceneWord(scene.model.waves.type)));
    for (int k = 0; k < entry.seeds; ++k) {
      AssessmentRun run;
      run.index = assessment.runs.size();
      run.id = fmt::format("{}_s{}", entry.name, k + 1);
      run.caseIndex = c;
      run.seedNumber = k + 1;
      run.scene = scene;
      run.scene.model.waves.seed = scene.model.waves.seed + k;
      run.scene.name = run.id;
      if (k == 0) {  // the seed changes nothing the scene's checks look at
        for (const DefIssue& issue : validateSceneDef(run.scene))
          caseLog.error(caseLog.locate(issue.keyPath, path), fmt::format("{}: {}", issue.keyPath, issue.message));
      }
      assessment.runs.push_back(std::move(run));
    }
    for (const Diagnostic& diagnostic : caseLog.sortedDiagnostics()) log.error(diagnostic.where, diagnostic.message);
  }
  if (!log.empty()) {
    // Every case meets the same problems with `set`: report one problem per place.
    std::vector<Diagnostic> unique;
    std::set<std::string> seen;
    for (const Diagnostic& diagnostic : log.sortedDiagnostics())
      if (seen.insert(diagnostic.format()).second) unique.push_back(diagnostic);
    throw SceneError(std::move(unique));
  }
  return assessment;
}

std::vector<std::filesystem::path> assessmentInputFiles(const Assessment& assessment) {
  std::vector<std::filesystem::path> files{assessment.path, assessment.scenePath};
  const auto add = [&files](const std::filesystem::path& file) {
    if (std::find(files.begin(), files.end(), file) == files.end()) files.push_back(file);
  };
  for (const AssessmentRun& run : assessment.runs) {
    const ModelDef& model = run.scene.model;
    if (model.waves.type == WaveType::Spectrum || model.waves.type == WaveType::Record)
      add(dataFilePath(model.waves.file, assessment.scenePath));
    if (model.top.type == TopType::Prescribed && model.top.motion == TopMotionType::Table)
      add(dataFilePath(model.top.file, assessment.scenePath));
  }
  return files;
}

}  // namespace buoysim::study
