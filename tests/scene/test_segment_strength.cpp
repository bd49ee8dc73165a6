// A segment's strength and fatigue keys (core/model/model_def.hpp): breaking_strength_N and
// proof_load_N on every line type, and tn_curve as a standard curve's name or {M, K}. Read
// from the file and from --set, refused at their line and column, left out of the scene's
// JSON when not given, and a chain's breaking strength recorded as given only when written.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scene/scene_loader.hpp"

namespace buoysim {
namespace {

// A synthetic rope (segment 0, lines 4-5) above a chain (segment 1, lines 6-8); `chain`
// adds keys to the chain's mapping at line 8.
std::string scene(const std::string& chain) {
  return "name: t\n"
         "line:\n"
         "  segments:\n"
         "    - {type: synthetic, length_m: 40, diameter_m: 0.036,\n"
         "       mass_per_length_kg_m: 0.6}\n"
         "    - type: chain\n"
         "      length_m: 30\n"
         "      axial_stiffness_N: 2.19e7\n" +
         chain;
}

// The loaded scene, or the loader's message.
struct Loaded {
  LoadedScene scene;
  std::string error;
};
Loaded load(const std::string& chain, const std::vector<std::string>& overrides = {}) {
  Loaded loaded;
  try {
    loaded.scene = parseScene(scene(chain), "t.yaml", overrides);
  } catch (const SceneError& error) {
    loaded.error = error.what();
  }
  return loaded;
}

TEST(SegmentStrength, ChainTakesBreakingStrengthProofLoadAndANamedCurve) {
  const Loaded loaded = load("      breaking_strength_N: 9.0e5\n"
                             "      proof_load_N: 6.3e5\n"
                             "      tn_curve: studless_chain\n");
  ASSERT_EQ(loaded.error, "");
  const SegmentDef& chain = loaded.scene.scene.model.line.segments[1];
  EXPECT_EQ(chain.breaking_strength_N, 9.0e5);
  ASSERT_TRUE(chain.proof_load_N);
  EXPECT_EQ(*chain.proof_load_N, 6.3e5);
  ASSERT_TRUE(chain.tn_curve);
  EXPECT_EQ(chain.tn_curve->standard, "studless_chain");
  // Where each was written: the assessment's "given" and its error positions come from here.
  EXPECT_EQ(loaded.scene.origins.at("line.segments[1].breaking_strength_N").line, 9);
  EXPECT_EQ(loaded.scene.origins.at("line.segments[1].tn_curve.standard").line, 11);
  EXPECT_EQ(loaded.scene.origins.at("line.segments[1].tn_curve.standard").column, 17);
}

TEST(SegmentStrength, CurveAsMAndK) {
  const Loaded loaded = load("      tn_curve: {M: 3.0, K: 316}\n");
  ASSERT_EQ(loaded.error, "");
  const TnCurveDef& curve = *loaded.scene.scene.model.line.segments[1].tn_curve;
  EXPECT_EQ(curve.standard, "");
  EXPECT_EQ(curve.slope_M, 3.0);
  EXPECT_EQ(curve.constant_K, 316.0);
}

TEST(SegmentStrength, NothingGivenKeepsTheSyntheticDefaultAndLeavesTheNewKeysOut) {
  const Loaded loaded = load("");
  ASSERT_EQ(loaded.error, "");
  const std::vector<SegmentDef>& segments = loaded.scene.scene.model.line.segments;
  EXPECT_EQ(segments[0].breaking_strength_N, 1.0e5);  // the synthetic rope's stiffness follows from it
  EXPECT_FALSE(segments[1].proof_load_N);
  EXPECT_FALSE(segments[1].tn_curve);
  EXPECT_FALSE(loaded.scene.origins.contains("line.segments[1].breaking_strength_N"));
  const nlohmann::json json = sceneToJson(loaded.scene.scene)["line"]["segments"][1];
  EXPECT_FALSE(json.contains("proof_load_N"));
  EXPECT_FALSE(json.contains("tn_curve"));
  EXPECT_TRUE(json.contains("breaking_strength_N"));  // as summaries always wrote it
}

TEST(SegmentStrength, GivenKeysAppearInTheJson) {
  const Loaded loaded = load("      proof_load_N: 6.3e5\n"
                             "      tn_curve: {M: 3.0, K: 316}\n");
  ASSERT_EQ(loaded.error, "");
  const nlohmann::json json = sceneToJson(loaded.scene.scene)["line"]["segments"][1];
  EXPECT_EQ(json["proof_load_N"], 6.3e5);
  EXPECT_EQ(json["tn_curve"]["M"], 3.0);
  EXPECT_EQ(json["tn_curve"]["K"], 316.0);
}

TEST(SegmentStrength, SetGivesACurveKeyByKey) {
  const Loaded loaded = load("", {"line.segments[1].tn_curve.M=4.09", "line.segments[1].tn_curve.K=1585",
                                  "line.segments[0].proof_load_N=5e4"});
  ASSERT_EQ(loaded.error, "");
  EXPECT_EQ(loaded.scene.scene.model.line.segments[1].tn_curve->slope_M, 4.09);
  EXPECT_EQ(*loaded.scene.scene.model.line.segments[0].proof_load_N, 5.0e4);
}

TEST(SegmentStrength, RefusesANonPositiveSlopeAtItsPosition) {
  EXPECT_EQ(load("      tn_curve: {M: 0, K: 316}\n").error,
            "t.yaml:9:21: error: line.segments[1].tn_curve.M: expected a value > 0, found 0");
  EXPECT_EQ(load("      tn_curve:\n"
                 "        M: 3\n"
                 "        K: -1\n")
                .error,
            "t.yaml:11:12: error: line.segments[1].tn_curve.K: expected a value > 0, found -1");
}

TEST(SegmentStrength, RefusesAMissingConstant) {
  EXPECT_EQ(load("      tn_curve: {M: 3}\n").error,
            "t.yaml:9:17: error: missing required key 'K' in line.segments[1].tn_curve");
}

TEST(SegmentStrength, RefusesAnUnknownCurveWithASuggestion) {
  EXPECT_EQ(load("      tn_curve: studles_chain\n").error,
            "t.yaml:9:17: error: line.segments[1].tn_curve.standard: unknown T-N curve 'studles_chain': expected M "
            "and K, or one of studlink_chain, studless_chain, baldt_kenter_link, six_strand_rope, spiral_strand_rope "
            "(did you mean 'studless_chain'?)");
}

TEST(SegmentStrength, RefusesANameWithItsOwnM) {
  EXPECT_EQ(load("      tn_curve: {standard: studless_chain, M: 3}\n").error,
            "t.yaml:9:44: error: key 'M' does not apply in line.segments[1].tn_curve: a standard curve has its own "
            "M and K; give either its name or M and K");
}

TEST(SegmentStrength, RefusesNonPositiveStrengths) {
  EXPECT_EQ(load("      breaking_strength_N: 0\n").error,
            "t.yaml:9:28: error: line.segments[1].breaking_strength_N: expected a value > 0, found 0");
  EXPECT_EQ(load("      proof_load_N: -5\n").error,
            "t.yaml:9:21: error: line.segments[1].proof_load_N: expected a value > 0, found -5");
}

}  // namespace
}  // namespace buoysim
