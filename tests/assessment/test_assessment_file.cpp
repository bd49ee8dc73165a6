// The assessment file (study/assessment/assessment_file.hpp): a condition becomes an ordinary
// scene by the scene's own overrides, each condition x seed one run; every bad input refused
// at its file:line:col (probabilities that do not sum to 1 at the conditions table, an unknown
// check with did-you-mean, a segment that lacks what a check needs at the segment).
#include <gtest/gtest.h>

#include <string>

#include "../scene/scene_test_dir.hpp"
#include "study/assessment/assessment_file.hpp"

namespace buoysim::study {
namespace {

// A buoy on chain to a sinker in a JONSWAP sea; `segment` ends the chain's mapping (line 11).
std::string siteScene(const std::string& segment) {
  return "name: site\n"
         "water: {depth_m: 20}\n"
         "waves: {type: jonswap, height_m: 1.0, period_s: 6, seed: 7}\n"
         "current: {speed_m_s: 0.2}\n"
         "anchor: {type: sinker, mass_kg: 3000, specific_gravity: 2.34, friction: 0.6}\n"
         "buoy: {mass_kg: 1200, diameter_m: 2.0, height_m: 2.5}\n"
         "line:\n"
         "  elements: 12\n"
         "  segments:\n"
         "    - {type: chain, length_m: 40, diameter_m: 0.022, mass_per_length_kg_m: 9.7,\n"
         "       axial_stiffness_N: 4.1e7" +
         segment + "}\n";
}
const std::string kGivenChain = ", breaking_strength_N: 4.4e5, proof_load_N: 3.1e5, tn_curve: studless_chain";

// The assessment file; `conditions` and `checks` are its two tables, from line 5.
std::string assessmentFile(const std::string& conditions, const std::string& checks) {
  return "name: site_assessment\n"
         "scene: site.yaml\n"
         "set: {simulation.duration_s: 300}\n"
         "design_life_years: 20\n"
         "conditions:\n" +
         conditions + "checks:\n" + checks;
}
const std::string kTwoConditions =
    "  - name: calm\n"                                                    // 6
    "    probability: 0.75\n"                                             // 7
    "    waves: {height_m: 0.5, period_s: 4, direction_deg: 270}\n"       // 8
    "    current: {speed_m_s: 0.8, direction_deg: 90}\n"                  // 9
    "  - name: rough\n"                                                   // 10
    "    hours_per_year: 2191.5\n"                                        // 11: 0.25 of 8766 h
    "    seeds: 2\n"                                                      // 12
    "    waves: {height_m: 1.5, spreading: 5}\n";                         // 13
const std::string kChecks = "  line_safety: {minimum_factor: 5}\n  fatigue: {}\n";

class AssessmentFile : public testing::SceneDirectoryTest {
 protected:
  AssessmentFile() : SceneDirectoryTest("buoysim_assessment_file_") {}
  std::string errorsOf(const std::string& conditions, const std::string& checks,
                       const std::string& segment = kGivenChain) {
    write(siteScene(segment), "site.yaml");
    const std::string path = write(assessmentFile(conditions, checks), "site.assess.yaml");
    try {
      loaded_ = loadAssessment(path);
    } catch (const SceneError& error) {
      return error.what();
    }
    return "loaded";
  }
  // The message with the folder taken out.
  std::string local(const std::string& message) const {
    std::string text = message;
    const std::string folder = dir_.string() + "/";
    for (std::size_t at = text.find(folder); at != std::string::npos; at = text.find(folder))
      text.erase(at, folder.size());
    return text;
  }
  Assessment loaded_;
};

TEST_F(AssessmentFile, EachConditionTimesSeedIsOneSceneWithTheConditionsKeysOverTheScene) {
  ASSERT_EQ(errorsOf(kTwoConditions, kChecks), "loaded");
  ASSERT_EQ(loaded_.runs.size(), 3u);
  EXPECT_EQ(loaded_.runs[0].id, "calm_s1");
  EXPECT_EQ(loaded_.runs[1].id, "rough_s1");
  EXPECT_EQ(loaded_.runs[2].id, "rough_s2");
  const SceneDef& calm = loaded_.runs[0].scene;
  EXPECT_EQ(calm.name, "calm_s1");
  EXPECT_EQ(calm.simulation.duration_s, 300.0);           // the file's set
  EXPECT_EQ(calm.model.waves.height_m, 0.5);              // the condition's
  EXPECT_EQ(calm.model.waves.period_s, 4.0);
  EXPECT_EQ(calm.model.waves.direction_deg, 270.0);
  EXPECT_EQ(calm.model.current.speed_m_s, 0.8);
  EXPECT_EQ(calm.model.current.direction_deg, 90.0);
  EXPECT_EQ(calm.model.waves.seed, 7);                    // the scene's seed for the first
  const SceneDef& rough2 = loaded_.runs[2].scene;
  EXPECT_EQ(rough2.model.waves.height_m, 1.5);
  EXPECT_EQ(rough2.model.waves.period_s, 6.0);            // not named by the condition: the scene's
  EXPECT_EQ(rough2.model.waves.spreading, 5.0);
  EXPECT_EQ(rough2.model.current.speed_m_s, 0.2);
  EXPECT_EQ(rough2.model.waves.seed, 8);                  // the second seed
  EXPECT_EQ(loaded_.runs[2].caseIndex, 1u);
  EXPECT_EQ(loaded_.runs[2].seedNumber, 2);
  ASSERT_EQ(loaded_.cases.size(), 2u);
  EXPECT_DOUBLE_EQ(loaded_.cases[1].probability, 0.25);   // 2191.5 h / 8766 h
  EXPECT_EQ(loaded_.cases[1].hoursPerYear, 2191.5);
  EXPECT_DOUBLE_EQ(loaded_.cases[0].hoursPerYear, 0.75 * 8766.0);
  EXPECT_EQ(loaded_.designLife_years, 20.0);
  ASSERT_TRUE(loaded_.checks.line_safety);
  EXPECT_EQ(loaded_.checks.line_safety->against, StrengthReference::ProofLoad);  // the default
  ASSERT_TRUE(loaded_.checks.fatigue);
  EXPECT_EQ(loaded_.checks.fatigue->life_factor, 3.0);   // API RP 2SK's default
  EXPECT_FALSE(loaded_.checks.watch_circle);
}

TEST_F(AssessmentFile, DesignStormsFollowTheConditionsWithTheirSeeds) {
  ASSERT_EQ(errorsOf(kTwoConditions + "design_storms:\n"
                                      "  - {name: storm_50y, return_period_years: 50, seeds: 3, waves: {height_m: 3}}\n",
                     kChecks),
            "loaded");
  ASSERT_EQ(loaded_.runs.size(), 6u);
  EXPECT_EQ(loaded_.runs[5].id, "storm_50y_s3");
  EXPECT_TRUE(loaded_.cases[2].designStorm);
  EXPECT_EQ(loaded_.cases[2].returnPeriod_years, 50.0);
  EXPECT_EQ(loaded_.runs[5].scene.model.waves.height_m, 3.0);
  EXPECT_EQ(loaded_.runs[5].scene.model.waves.seed, 9);
}

// Just inside and just outside the 1e-6 of the rule.
TEST_F(AssessmentFile, ProbabilitiesMustSumToOneWithinOneInAMillion) {
  const auto twoWith = [](const std::string& second) {
    return "  - {name: a, probability: 0.5}\n  - {name: b, probability: " + second + "}\n";
  };
  EXPECT_EQ(errorsOf(twoWith("0.5000009"), kChecks), "loaded");
  EXPECT_EQ(local(errorsOf(twoWith("0.5000011"), kChecks)),
            "site.assess.yaml:6:3: error: conditions: the conditions' probabilities sum to 1.0000011 (hours_per_year "
            "counted as h / 8766 h), expected 1 within 1e-06");
  EXPECT_EQ(local(errorsOf(twoWith("0.4"), kChecks)),
            "site.assess.yaml:6:3: error: conditions: the conditions' probabilities sum to 0.9 (hours_per_year "
            "counted as h / 8766 h), expected 1 within 1e-06");
}

TEST_F(AssessmentFile, ProbabilityOrHoursOnceEach) {
  EXPECT_EQ(local(errorsOf("  - {name: a, probability: 0.5, hours_per_year: 4383}\n", kChecks)),
            "site.assess.yaml:6:5: error: conditions[0]: give either probability or hours_per_year");
  EXPECT_EQ(local(errorsOf("  - {name: a, probability: 1.5}\n", kChecks)),
            "site.assess.yaml:6:28: error: conditions[0].probability: expected a probability from 0 to 1, found 1.5");
}

TEST_F(AssessmentFile, RefusesAnUnknownCheckWithASuggestion) {
  EXPECT_EQ(local(errorsOf(kTwoConditions, "  line_safty: {}\n")),
            "site.assess.yaml:15:3: error: unknown key 'line_safty' in checks (did you mean 'line_safety'?)");
}

TEST_F(AssessmentFile, RefusesAnUnknownKeyOfACheckAndOfACondition) {
  EXPECT_EQ(local(errorsOf(kTwoConditions, "  fatigue: {life_factr: 3}\n")),
            "site.assess.yaml:15:13: error: unknown key 'life_factr' in checks.fatigue (did you mean 'life_factor'?)");
  EXPECT_EQ(local(errorsOf("  - {name: a, probabilty: 1}\n", kChecks)),
            "site.assess.yaml:6:5: error: conditions[0]: give either probability or hours_per_year\n"
            "site.assess.yaml:6:15: error: unknown key 'probabilty' in conditions[0] (did you mean 'probability'?)");
}

TEST_F(AssessmentFile, AConditionsSceneKeysAreCheckedLikeTheScenes) {
  EXPECT_EQ(local(errorsOf("  - {name: a, probability: 1, waves: {heigt_m: 2}}\n", kChecks)),
            "site.assess.yaml:6:39: error: unknown key 'heigt_m' in waves (did you mean 'height_m'?)");
  EXPECT_EQ(local(errorsOf("  - {name: a, probability: 1, waves: {height_m: -2}}\n", kChecks)),
            "site.assess.yaml:6:49: error: waves.height_m: expected a value > 0, found -2");
}

TEST_F(AssessmentFile, SeedsNeedASeaDrawnAtRandom) {
  EXPECT_EQ(local(errorsOf("  - {name: a, probability: 1, seeds: 2, waves: {type: airy}}\n", kChecks)),
            "site.assess.yaml:6:38: error: conditions[0].seeds: 2 seeds need a sea drawn at random (waves.type jonswap "
            "or spectrum); this case's sea is 'airy'");
}

TEST_F(AssessmentFile, ASegmentWithoutWhatACheckNeedsIsNamedInTheScene) {
  EXPECT_EQ(local(errorsOf(kTwoConditions, kChecks, "")),
            "site.yaml:10:7: error: line.segments[0] (chain): the line safety check needs proof_load_N (the proof "
            "load the tension is compared with); the assessment 'site_assessment' names it\n"
            "site.yaml:10:7: error: line.segments[0] (chain): the fatigue check needs tn_curve (a standard curve's "
            "name or {M, K}); the assessment 'site_assessment' names it\n"
            "site.yaml:10:7: error: line.segments[0] (chain): the fatigue check needs breaking_strength_N (the T-N "
            "curve's ranges are over it); the assessment 'site_assessment' names it");
}

TEST_F(AssessmentFile, ACheckTheSceneCannotTakeIsRefusedAtTheCheck) {
  EXPECT_EQ(local(errorsOf(kTwoConditions, "  light_tilt: {}\n")),
            "site.assess.yaml:15:15: error: checks.light_tilt: the light's tilt is checked on a spar (buoy.model: "
            "spar); the scene's buoy does not tilt");
}

TEST_F(AssessmentFile, RefusesBadCriteria) {
  EXPECT_EQ(local(errorsOf(kTwoConditions, "  watch_circle: {}\n")),
            "site.assess.yaml:15:17: error: missing required key 'allowed_radius_m' in checks.watch_circle");
  EXPECT_EQ(local(errorsOf(kTwoConditions, "  line_safety: {minimum_factor: 0}\n")),
            "site.assess.yaml:15:33: error: checks.line_safety.minimum_factor: expected a value > 0, found 0");
  EXPECT_EQ(local(errorsOf(kTwoConditions, "  line_safety: {against: proof}\n")),
            "site.assess.yaml:15:26: error: checks.line_safety.against: expected one of proof_load, "
            "breaking_strength, found 'proof'");
  EXPECT_EQ(local(errorsOf(kTwoConditions, "  {}\n")),
            "site.assess.yaml:15:3: error: checks: expected at least one check: line_safety, sinker_holding, "
            "anchor_uplift, chain_on_seabed, reserve_buoyancy, watch_circle, light_tilt, fatigue");
}

TEST_F(AssessmentFile, RefusesTwoCasesOfOneName) {
  EXPECT_EQ(local(errorsOf("  - {name: a, probability: 0.5}\n  - {name: a, probability: 0.5}\n", kChecks)),
            "site.assess.yaml:7:12: error: conditions[1].name: a second case named 'a': each condition and storm "
            "needs its own name");
}

}  // namespace
}  // namespace buoysim::study
