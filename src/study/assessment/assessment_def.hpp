// The assessment file's defs (`*.assess.yaml`, issue 23) and their field tables, read with the
// scenes' own reader (scene/tree_reader.hpp): unknown keys are errors with did-you-mean, every
// problem at file:line:col, units from the keys' suffixes. study/assessment/assessment_file.hpp turns a
// read AssessmentDef into runs.
//
//   name: harbour_entrance
//   scene: harbour_entrance.yaml          # relative to this file
//   set: {simulation.duration_s: 1200}    # optional: key paths applied to every run, like --set
//   design_life_years: 20
//   conditions:                           # the site's sea states: probability or hours_per_year
//     - name: ebb_calm
//       probability: 0.2
//       waves: {height_m: 0.5, period_s: 4.5, direction_deg: 250, spreading: 2}
//       current: {speed_m_s: 0.8, direction_deg: 70}
//       wind: {speed_m_s: 6, direction_deg: 250}
//   design_storms:
//     - {name: storm_50y, return_period_years: 50, seeds: 5, waves: {height_m: 2.5, period_s: 8}}
//   checks:
//     line_safety: {minimum_factor: 5, against: proof_load}
//     fatigue: {life_factor: 3}
//
// A condition becomes a scene as a sweep's grid point does: its `waves`, `current` and `wind`
// are the scene's own sections, applied over the scene (after `set`) exactly as
// `--set waves={...}` would be, keys the condition does not name keeping the scene's values.
// Each condition x seed is then one ordinary run. The checks' defaults and their sources are
// documented beside each member, and in scenes/ASSESS.md.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "scene/scene_schema.hpp"

namespace buoysim::study {

// A scene section written in the assessment file (a condition's `waves`, the file's `set`),
// kept as its YAML so that it is applied to the scene by the scene's own reader, with the
// scene's checks and the file's positions.
struct SceneYaml {
  YAML::Node node;
};
// Takes any mapping; what its keys mean is for the scene's reader when it is applied.
std::optional<std::string> parseLeaf(const YAML::Node& node, SceneYaml& value);
// As the file wrote it, in flow style ({height_m: 1.5, period_s: 6}), for `check`'s table.
std::string parameterText(const SceneYaml& value);

// One of the site's conditions (a sea state with its current and wind), or a design storm.
struct ConditionDef {
  std::string name;                      // required: names its runs and the report's rows
  std::optional<double> probability;     // of occurrence, 0..1; or
  std::optional<double> hours_per_year;  // its duration in a year (probability = h / 8766 h)
  int seeds = 1;                         // runs with waves.seed, seed + 1, ... (a drawn sea only)
  std::optional<SceneYaml> waves;        // the scene's `waves` keys this condition sets
  std::optional<SceneYaml> current;      // the scene's `current` keys
  std::optional<SceneYaml> wind;         // the scene's `wind` keys
};

struct DesignStormDef {
  std::string name;
  double return_period_years = 0.0;  // required, > 0: for the report
  int seeds = 0;                     // required, >= 1
  std::optional<SceneYaml> waves;
  std::optional<SceneYaml> current;
  std::optional<SceneYaml> wind;
};

// Which strength the line's safety factor divides.
enum class StrengthReference {
  ProofLoad,        // the segment's proof_load_N
  BreakingStrength  // its breaking_strength_N (MBL)
};

// Which statistic of each run's tension the line check takes.
enum class TensionStatistic {
  Max,                // the largest sample of the analysis window
  MostProbableMaximum  // the Rayleigh MPM over the scene's analysis.storm_duration_s
};

// Line safety factor: strength / tension >= minimum_factor for every segment in every run.
// Default 5 against the proof load: the issue's reading of IALA Guideline G1066 (2009), "The
// Design of Floating Aid to Navigation Moorings", and of IALA's CALMAR tool, for chain.
struct LineSafetyCheckDef {
  double minimum_factor = 5.0;
  StrengthReference against = StrengthReference::ProofLoad;
  TensionStatistic statistic = TensionStatistic::Max;
};

// Sinker holding: friction x (submerged weight - uplift) / horizontal load >= minimum_factor,
// at the run's largest horizontal load (the line's pull on the sinker); the friction is the
// scene's anchor.friction (the seabed's on the block). Default 1.5 (IALA G1066 for a sinker).
struct SinkerHoldingCheckDef {
  double minimum_factor = 1.5;
};

// Uplift at the anchor: the share of the analysis window during which the line pulls the
// anchor upwards by more than tolerance_deg must not exceed maximum_share. Default 0: a drag
// anchor or a sinker must not be lifted (API RP 2SK 3rd ed., 2005, for drag anchors: no uplift
// in the intact design). The tolerance, 1 deg by default, is a numerical allowance (a grounded
// node sits a little into the seabed spring), not a design allowance.
struct AnchorUpliftCheckDef {
  double maximum_share = 0.0;
  double tolerance_deg = 1.0;
};

// Chain on the seabed at the sinker: at the instant of each run's largest horizontal pull on
// the anchor, at least minimum_length_m of line lies on the seabed next to it (elements whose
// upper node is in seabed contact, counted from the anchor), so that the anchor is pulled
// along the bed (IALA G1066's rule for a sinker's ground chain). Default 1 m: some chain left
// on the bed; the number is this project's, a site's own length replaces it.
struct ChainOnSeabedCheckDef {
  double minimum_length_m = 1.0;
};

// Reserve buoyancy: the buoy's smallest freeboard (its top above the local surface) is at
// least minimum_freeboard_m, and its top is awash (freeboard <= 0) no more than
// maximum_awash_share of the analysis window. Defaults 0 m and 0.
struct ReserveBuoyancyCheckDef {
  double minimum_freeboard_m = 0.0;
  double maximum_awash_share = 0.0;
};

// Watch circle: the buoy's largest horizontal offset from the anchor stays within
// allowed_radius_m (required: it is the site's, from the fairway's width).
struct WatchCircleCheckDef {
  double allowed_radius_m = 0.0;
};

// A spar's tilt against its light's vertical divergence: the largest tilt stays within
// allowed_tilt_deg; 0 (the default) takes the light's vertical divergence
// (buoy.light.vertical_divergence_deg), within which the beam still reaches the horizon (the
// model's own rule for the light's visibility, core/frame.hpp lightVisible).
struct LightTiltCheckDef {
  double allowed_tilt_deg = 0.0;
};

// Fatigue: life >= life_factor x design life for every segment (API RP 2SK 3rd ed., 2005,
// its fatigue safety factor of 3 for inspectable components). Rainflow (ASTM E1049-85) per
// element per run, Miner's sum against the segment's tn_curve, scaled to hours per year.
struct FatigueCheckDef {
  double life_factor = 3.0;
};

struct ChecksDef {
  std::optional<LineSafetyCheckDef> line_safety;
  std::optional<SinkerHoldingCheckDef> sinker_holding;
  std::optional<AnchorUpliftCheckDef> anchor_uplift;
  std::optional<ChainOnSeabedCheckDef> chain_on_seabed;
  std::optional<ReserveBuoyancyCheckDef> reserve_buoyancy;
  std::optional<WatchCircleCheckDef> watch_circle;
  std::optional<LightTiltCheckDef> light_tilt;
  std::optional<FatigueCheckDef> fatigue;
};

struct AssessmentDef {
  std::string name;                  // output/<name>/ by default
  std::string description;
  std::string scene;                 // required, relative to the assessment file
  std::optional<SceneYaml> set;      // key paths applied to every run before its condition
  double design_life_years = 0.0;    // required, > 0
  std::vector<ConditionDef> conditions;      // required, non-empty
  std::vector<DesignStormDef> design_storms;
  ChecksDef checks;                  // required: at least one
};

// --- The field tables (as the scene's, core/model/model_schema.hpp).

template <class S, class Field>
  requires RecordOf<S, ConditionDef>
void describe(S& condition, Field&& field) {
  field("name", condition.name, kRequired);
  field("probability", condition.probability);
  field("hours_per_year", condition.hours_per_year);
  field("seeds", condition.seeds);
  field("waves", condition.waves);
  field("current", condition.current);
  field("wind", condition.wind);
}

template <class S, class Field>
  requires RecordOf<S, DesignStormDef>
void describe(S& storm, Field&& field) {
  field("name", storm.name, kRequired);
  field("return_period_years", storm.return_period_years, kRequired);
  field("seeds", storm.seeds, kRequired);
  field("waves", storm.waves);
  field("current", storm.current);
  field("wind", storm.wind);
}

template <class S, class Field>
  requires RecordOf<S, LineSafetyCheckDef>
void describe(S& check, Field&& field) {
  field("minimum_factor", check.minimum_factor);
  field("against", check.against);
  field("statistic", check.statistic);
}

template <class S, class Field>
  requires RecordOf<S, SinkerHoldingCheckDef>
void describe(S& check, Field&& field) {
  field("minimum_factor", check.minimum_factor);
}

template <class S, class Field>
  requires RecordOf<S, AnchorUpliftCheckDef>
void describe(S& check, Field&& field) {
  field("maximum_share", check.maximum_share);
  field("tolerance_deg", check.tolerance_deg);
}

template <class S, class Field>
  requires RecordOf<S, ChainOnSeabedCheckDef>
void describe(S& check, Field&& field) {
  field("minimum_length_m", check.minimum_length_m);
}

template <class S, class Field>
  requires RecordOf<S, ReserveBuoyancyCheckDef>
void describe(S& check, Field&& field) {
  field("minimum_freeboard_m", check.minimum_freeboard_m);
  field("maximum_awash_share", check.maximum_awash_share);
}

template <class S, class Field>
  requires RecordOf<S, WatchCircleCheckDef>
void describe(S& check, Field&& field) {
  field("allowed_radius_m", check.allowed_radius_m, kRequired);
}

template <class S, class Field>
  requires RecordOf<S, LightTiltCheckDef>
void describe(S& check, Field&& field) {
  field("allowed_tilt_deg", check.allowed_tilt_deg);
}

template <class S, class Field>
  requires RecordOf<S, FatigueCheckDef>
void describe(S& check, Field&& field) {
  field("life_factor", check.life_factor);
}

template <class S, class Field>
  requires RecordOf<S, ChecksDef>
void describe(S& checks, Field&& field) {
  field("line_safety", checks.line_safety);
  field("sinker_holding", checks.sinker_holding);
  field("anchor_uplift", checks.anchor_uplift);
  field("chain_on_seabed", checks.chain_on_seabed);
  field("reserve_buoyancy", checks.reserve_buoyancy);
  field("watch_circle", checks.watch_circle);
  field("light_tilt", checks.light_tilt);
  field("fatigue", checks.fatigue);
}

template <class S, class Field>
  requires RecordOf<S, AssessmentDef>
void describe(S& assessment, Field&& field) {
  field("name", assessment.name, kRequired);
  field("description", assessment.description);
  field("scene", assessment.scene, kRequired);
  field("set", assessment.set);
  field("design_life_years", assessment.design_life_years, kRequired);
  field("conditions", assessment.conditions, kRequired);
  field("design_storms", assessment.design_storms);
  field("checks", assessment.checks, kRequired);
}

constexpr const char* sceneWord(StrengthReference reference) {
  return reference == StrengthReference::ProofLoad ? "proof_load" : "breaking_strength";
}
constexpr const char* sceneWord(TensionStatistic statistic) {
  return statistic == TensionStatistic::Max ? "max" : "most_probable_maximum";
}

}  // namespace buoysim::study

namespace buoysim {

template <>
struct EnumValues<study::StrengthReference> {
  static constexpr std::array values{study::StrengthReference::ProofLoad, study::StrengthReference::BreakingStrength};
};
template <>
struct EnumValues<study::TensionStatistic> {
  static constexpr std::array values{study::TensionStatistic::Max, study::TensionStatistic::MostProbableMaximum};
};

}  // namespace buoysim
