// Scene files: every documented error message with its exact line and column, and the
// shipped scenes (they load cleanly and round-trip to JSON). The --set overrides:
// test_scene_overrides.cpp.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scene/scene_loader.hpp"
#include "scene/suggest.hpp"
#include "scene_test_dir.hpp"

namespace buoysim {
namespace {

namespace fs = std::filesystem;

// Each test writes its scenes into a directory of its own.
class SceneFiles : public testing::SceneDirectoryTest {
 protected:
  SceneFiles() : SceneDirectoryTest("buoysim_scene_test_") {}
};

// --- One problem per file: the file, the expected message after "<file>:".
struct BadScene {
  const char* label;
  const char* yaml;
  const char* expected;
};

class BadSceneMessage : public SceneFiles, public ::testing::WithParamInterface<BadScene> {};

TEST_P(BadSceneMessage, SaysWhatAndWhere) {
  const std::string path = write(GetParam().yaml);
  EXPECT_EQ(testing::loadingSays(path), path + ":" + GetParam().expected);
}

const BadScene kBadScenes[] = {
    {"UnknownKeySuggestsTheNearest",
     "name: test\nline:\n  segments:\n    - type: synthetic\n      length_m: 80\n      diamter: 0.036\n",
     "6:7: error: unknown key 'diamter' in line.segments[0] (did you mean 'diameter_m'?)"},
    {"UnknownKeyFarFromAnyListsTheKeys",
     "name: test\nwater: {depth_m: 60, salinity: 35}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:22: error: unknown key 'salinity' in water (expected one of: depth_m, density_kg_m3, gravity_m_s2)"},
    {"UnknownTopLevelKey", "name: test\nwaevs: {height_m: 2}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:1: error: unknown key 'waevs' at the top level (did you mean 'waves'?)"},
    {"NumberGivenASequence", "name: test\nwater:\n  depth_m: [60]\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "3:12: error: water.depth_m: expected a number, found a sequence"},
    {"NumberGivenAWord", "name: test\nwater:\n  depth_m: deep\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "3:12: error: water.depth_m: expected a number, found 'deep'"},
    {"SectionGivenANumber", "name: test\nwaves: 2\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:8: error: waves: expected a mapping, found '2'"},
    {"DecimalComma", "name: test\nwaves:\n  height_m: 1,5\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "3:13: error: waves.height_m: expected a number, found '1,5' (the decimal separator is '.')"},
    {"DecimalCommaInAFlowMapping",
     "name: test\nwaves: {height_m: 1,5}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:21: error: unknown key '5' in waves (inside {...} a ',' separates entries: write decimals with '.', e.g. "
     "1.5)"},
    {"DecimalCommasInAFlowMapping",
     "name: test\nwaves: {height_m: 1,5, period_s: 9,5}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:36: error: duplicate key '5' in waves (first given at 2:21) (inside {...} a ',' separates entries: write "
     "decimals with '.', e.g. 1.5)"},
    {"TrailingLetters", "name: test\nwaves:\n  period_s: 12abc\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "3:13: error: waves.period_s: expected a number, found '12abc'"},
    {"NotANumber", "name: test\nwaves:\n  period_s: nan\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "3:13: error: waves.period_s: expected a finite number, found 'nan'"},
    {"Infinity", "name: test\nwaves:\n  period_s: .inf\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "3:13: error: waves.period_s: expected a finite number, found '.inf'"},
    {"QuotedNumber", "name: test\nwaves:\n  period_s: \"10\"\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "3:13: error: waves.period_s: expected a number, found the quoted string '10' (write it without quotes)"},
    {"FractionForAnInteger", "name: test\nline:\n  elements: 40.5\n  segments: [{type: synthetic, length_m: 80}]\n",
     "3:13: error: line.elements: expected an integer, found '40.5'"},
    {"BooleanSpeltYes",
     "name: test\nline:\n  segments: [{type: synthetic, length_m: 80}]\nsimulation: {element_tensions: yes}\n",
     "4:32: error: simulation.element_tensions: expected true or false, found 'yes'"},
    {"BadEnumSuggests", "name: test\nwaves: {type: airyy}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:15: error: waves.type: expected one of airy, jonswap, spectrum, record, none, found 'airyy' (did you mean 'airy'?)"},
    {"BadEnumListsTheValues", "name: test\nline:\n  segments:\n    - type: rope\n      length_m: 80\n",
     "4:13: error: line.segments[0].type: expected one of synthetic, chain, wire, found 'rope'"},
    {"MissingRequiredKeyAtItsMapping", "name: test\nline:\n  segments:\n    - type: synthetic\n      diameter_m: 0.03\n",
     "4:7: error: missing required key 'length_m' in line.segments[0]"},
    {"MissingName", "# no name\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:1: error: missing required key 'name' at the top level"},
    {"MissingStiffnessOfAWire", "name: test\nline:\n  segments:\n    - {type: wire, length_m: 80}\n",
     "4:7: error: missing required key 'axial_stiffness_N' in line.segments[0]"},
    {"KeyThatDoesNotApply",
     "name: test\nline:\n  segments:\n    - {type: synthetic, length_m: 80, axial_stiffness_N: 1e8}\n",
     "4:39: error: key 'axial_stiffness_N' does not apply in line.segments[0]: EA is for chain and wire segments; "
     "a synthetic rope's stiffness follows from breaking_strength_N"},
    {"NegativeLength", "name: test\nline:\n  segments:\n    - type: synthetic\n      length_m: -80\n",
     "5:17: error: line.segments[0].length_m: expected a value > 0, found -80"},
    {"ZeroElements", "name: test\nline:\n  elements: 0\n  segments: [{type: synthetic, length_m: 80}]\n",
     "3:13: error: line.elements: expected between 1 and 2000 elements, found 0"},
    {"TooFewElementsForTheJoints",
     "name: test\nline:\n  elements: 2\n  segments: [{type: synthetic, length_m: 40}, {type: synthetic, length_m: "
     "40}]\n  clumps: [{at_m: 22, mass_kg: 54}]\n",
     "3:13: error: line.elements: segment joints and clumps divide the line into 3 pieces, each needing an "
     "element; expected at least 3 elements, found 2"},
    {"NoSegments", "name: test\nline:\n  segments: []\n", "3:13: error: line.segments: expected at least one segment, found none"},
    {"RopeShorterThanTheDepth", "name: test\nline:\n  segments:\n    - {type: synthetic, length_m: 50}\n",
     "4:5: error: line.segments: the line is 50 m long (unstretched), shorter than water.depth_m - "
     "buoy.height_m = 60 - 4 = 56 m: the buoy could not reach the surface"},
    {"ClumpBeyondTheEnd",
     "name: test\nline:\n  segments: [{type: synthetic, length_m: 80}]\n  clumps:\n    - {at_m: 95, mass_kg: 54}\n",
     "5:14: error: line.clumps[0].at_m: the clump at 95 m is beyond the end of the line, which is 80 m long; "
     "expected 0 <= at_m < 80"},
    {"BreakingWave", "name: test\nwaves: {height_m: 25}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:19: error: waves.height_m: a 25 m wave of period 10 s in 60 m of water would break: H/L = 0.1625 "
     "with wavelength L = 153.8 m, expected H/L < tanh(kh)/7 = 0.1407 (H < 21.65 m)"},
    {"SinkingBuoyPointsAtItsSection",
     "name: test\nbuoy: {diameter_m: 0.2}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:7: error: buoy.mass_kg: a buoy of 300 kg sinks: fully submerged it displaces only 128.8 kg of water "
     "(diameter 0.2 m, height 4 m)"},
    {"OutputStepLongerThanTheRun",
     "name: test\nline:\n  segments: [{type: synthetic, length_m: 80}]\nsimulation:\n  duration_s: 10\n  "
     "output_dt_s: 20\n  analysis_start_s: 0\n",
     "6:16: error: simulation.output_dt_s: expected 0 < output_dt_s <= duration_s = 10, found 20"},
    {"DuplicateKey", "name: test\nwaves:\n  height_m: 1\n  height_m: 2\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "4:3: error: duplicate key 'height_m' in waves (first given at 3:3)"},
    {"DuplicateKeyInAListEntry", "name: test\nline:\n  segments:\n    - {type: synthetic, length_m: 80, length_m: 90}\n",
     "4:39: error: duplicate key 'length_m' in line.segments[0] (first given at 4:25)"},
    {"YamlSyntaxError", "name: test\nwater: {depth_m: 60\nline: 3\n", "3:5: error: invalid YAML: end of map flow not found"},
    {"BadName", "name: my run\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "1:7: error: name: expected a name of letters, digits, '_', '-' and '.' not starting with '.' (it names the "
     "output directory), found 'my run'"},
    {"NotAMapping", "- name: test\n", "1:1: error: expected a mapping of keys ('name', 'line', ...), found a sequence"},
    // A value that failed to read keeps its default (80 m here, shorter than 196 m):
    // no second message about the line's length.
    {"FailedValueIsNotValidatedAgain",
     "name: test\nwater: {depth_m: 200}\nline:\n  segments: [{type: synthetic, length_m: 8O}]\n",
     "4:42: error: line.segments[0].length_m: expected a number, found '8O'"},
    // Nor about a check computed from it: the default depth (60 m) is not the file's.
    {"FailedInputIsNotUsedByChecks",
     "name: test\nwater:\n  depth_m: 2OO\nline:\n  segments: [{type: synthetic, length_m: 50}]\n",
     "3:12: error: water.depth_m: expected a number, found '2OO'"},
    {"CurrentTableDepthsMustIncrease",
     "name: t\ncurrent:\n  profile: table\n  table:\n    - {depth_m: 0, speed_m_s: 0.5, direction_deg: 0}\n"
     "    - {depth_m: 0, speed_m_s: 0.2, direction_deg: 90}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "6:17: error: current.table[1].depth_m: expected depths increasing down the table: 0 m follows 0 m"},
    {"CurrentTableSpeedMustNotBeNegative",
     "name: t\ncurrent:\n  profile: table\n  table:\n    - {depth_m: 0, speed_m_s: -0.2, direction_deg: 0}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "5:31: error: current.table[0].speed_m_s: expected a value >= 0, found -0.2"},
    {"CurrentTableDepthInsideTheWater",
     "name: t\ncurrent:\n  profile: table\n  table:\n    - {depth_m: 70, speed_m_s: 0.2, direction_deg: 0}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "5:17: error: current.table[0].depth_m: expected a depth between 0 (the mean surface) and water.depth_m = 60 m, "
     "found 70"},
    {"CurrentTableNeedsItsRows", "name: t\ncurrent: {profile: table}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:10: error: missing required key 'table' in current"},
    {"CurrentTableRowNeedsADirection",
     "name: t\ncurrent:\n  profile: table\n  table: [{depth_m: 0, speed_m_s: 0.5}]\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "4:11: error: missing required key 'direction_deg' in current.table[0]"},
    {"CurrentSpeedDoesNotApplyToATable",
     "name: t\ncurrent:\n  profile: table\n  speed_m_s: 0.4\n  table: [{depth_m: 0, speed_m_s: 0.5, direction_deg: 0}]\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "4:3: error: key 'speed_m_s' does not apply in current: a 'table' profile takes speed and direction from its rows"},
    {"CurrentTableOnlyForTheTableProfile", "name: t\ncurrent:\n  profile: uniform\n  table: []\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "4:3: error: key 'table' does not apply in current: table is for 'profile: table'"},
    {"PowerExponentOnlyForThePowerProfile", "name: t\ncurrent: {power_exponent: 7}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:11: error: key 'power_exponent' does not apply in current: power_exponent is for 'profile: power'"},
    {"PowerExponentMustBePositive", "name: t\ncurrent: {profile: power, power_exponent: 0}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:43: error: current.power_exponent: expected a value > 0, found 0"},
    {"UnknownCurrentProfileSuggests", "name: t\ncurrent: {profile: powr}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:20: error: current.profile: expected one of uniform, power, table, found 'powr' (did you mean 'power'?)"},
    {"SeabedFrictionMustNotBeNegative", "name: t\nseabed: {friction: -1}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:20: error: seabed.friction: expected a value >= 0, found -1"},
    // The seabed's stiffness per node or per unit area, never both; its damping likewise.
    {"SeabedStiffnessGivenTwice", "name: t\nseabed: {stiffness_N_m: 1.0e5, stiffness_Pa_m: 3.0e6}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:10: error: key 'stiffness_N_m' does not apply in seabed: the stiffness is already given per unit area "
     "(stiffness_Pa_m); give one of the two"},
    {"SeabedDampingPerAreaNeedsAStiffnessPerArea", "name: t\nseabed: {damping_Pa_s_m: 3.0e5}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:10: error: key 'damping_Pa_s_m' does not apply in seabed: a damping per unit area goes with a stiffness per "
     "unit area (stiffness_Pa_m); with stiffness_N_m give damping_ratio"},
    {"SeabedDampingGivenTwice",
     "name: t\nseabed: {stiffness_Pa_m: 3.0e6, damping_ratio: 0.5, damping_Pa_s_m: 3.0e5}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:53: error: key 'damping_Pa_s_m' does not apply in seabed: the damping is already given as a share of critical "
     "(damping_ratio); give one of the two"},
    {"SeabedStiffnessPerAreaMustNotBeNegative", "name: t\nseabed: {stiffness_Pa_m: -3}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:26: error: seabed.stiffness_Pa_m: expected a value >= 0, found -3"},
    // A sinker's keys, where they apply and what they must be.
    {"FixedAnchorHasNoMass", "name: t\nanchor: {type: fixed, mass_kg: 2000}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:23: error: key 'mass_kg' does not apply in anchor: a 'fixed' anchor is a point; the block's keys are for "
     "'type: sinker'"},
    {"SinkerNeedsItsMass", "name: t\nanchor: {type: sinker, friction: 0.6}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:9: error: missing required key 'mass_kg' in anchor"},
    {"SinkerHeavierThanWater", "name: t\nanchor: {type: sinker, mass_kg: 500, friction: 0.6, specific_gravity: 0.9}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:71: error: anchor.specific_gravity: expected a specific gravity > 1 (a sinker heavier than the water), found 0.9"},
    {"SinkerFootprintNeedsAPerAreaSeabed",
     "name: t\nanchor: {type: sinker, mass_kg: 500, friction: 0.6, footprint_m2: 1.2}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:67: error: anchor.footprint_m2: does not apply: the seabed's stiffness is per node (seabed.stiffness_N_m), and "
     "the sinker, one node, gets that spring; give seabed.stiffness_Pa_m for a contact per unit area"},
    {"SinkerOnAPerAreaSeabedNeedsItsFootprint",
     "name: t\nseabed: {stiffness_Pa_m: 3.0e6}\nanchor: {type: sinker, mass_kg: 500, friction: 0.6}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "3:9: error: anchor.footprint_m2: expected the sinker's base area > 0: the seabed's stiffness is per unit area "
     "(seabed.stiffness_Pa_m) and acts on it"},
    {"UnknownAnchorTypeSuggests", "name: t\nanchor: {type: sinkr}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:16: error: anchor.type: expected one of fixed, sinker, found 'sinkr' (did you mean 'sinker'?)"},
    // The fixed-step method's keys, and only with it.
    {"StepOnlyForGeneralizedAlpha", "name: t\nsimulation:\n  integrator: {method: bdf2, step_s: 0.001}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "3:30: error: key 'step_s' does not apply in simulation.integrator: it is a setting of 'method: generalized_alpha'"},
    {"RhoInfinityWithinZeroAndOne",
     "name: t\nsimulation:\n  integrator: {method: generalized_alpha, rho_infinity: 1.2}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "3:57: error: simulation.integrator.rho_infinity: expected a spectral radius 0 <= rho_infinity <= 1 (1: no "
     "numerical damping), found 1.2"},
    {"WaveDirectionMustBeFinite", "name: t\nwaves: {direction_deg: .nan}\nline:\n  segments: [{type: synthetic, length_m: 80}]\n",
     "2:24: error: waves.direction_deg: expected a finite number, found '.nan'"},
};

INSTANTIATE_TEST_SUITE_P(Scene, BadSceneMessage, ::testing::ValuesIn(kBadScenes),
                         [](const auto& test) { return std::string(test.param.label); });

TEST_F(SceneFiles, EveryProblemIsReportedInFileOrder) {
  const std::string path = write(
      "name: test\n"
      "line:\n"
      "  elements: 0\n"
      "  segments:\n"
      "    - {type: synthetic, length_m: -80, diamter: 1}\n"
      "waves: {height_m: abc}\n");
  EXPECT_EQ(testing::loadingSays(path), path + ":3:13: error: line.elements: expected between 1 and 2000 elements, found 0\n" +
                                path + ":5:35: error: line.segments[0].length_m: expected a value > 0, found -80\n" +
                                path + ":5:40: error: unknown key 'diamter' in line.segments[0] (did you mean "
                                       "'diameter_m'?)\n" +
                                path + ":6:19: error: waves.height_m: expected a number, found 'abc'");
}

TEST_F(SceneFiles, FailedValueDoesNotHideUnrelatedChecks) {
  const std::string path = write("name: test\nline:\n  segments:\n    - {type: synthetic, length_m: 50, diameter_m: x}\n");
  EXPECT_EQ(testing::loadingSays(path), path + ":4:5: error: line.segments: the line is 50 m long (unstretched), shorter than "
                                   "water.depth_m - buoy.height_m = 60 - 4 = 56 m: the buoy could not reach the surface\n" +
                                path + ":4:51: error: line.segments[0].diameter_m: expected a number, found 'x'");
}

TEST_F(SceneFiles, ErrorsListOneDiagnosticPerProblem) {
  const std::string path = write("name: test\nwaves: {height_m: x, period_s: y}\nline: {segments: []}\n");
  try {
    loadScene(path);
    FAIL() << "loaded";
  } catch (const SceneError& error) {
    ASSERT_EQ(error.diagnostics().size(), 3u);
    EXPECT_EQ(error.diagnostics()[0].where.line, 2);
    EXPECT_EQ(error.diagnostics()[0].where.column, 19);
    EXPECT_EQ(error.diagnostics()[2].message, "line.segments: expected at least one segment, found none");
  }
}

TEST_F(SceneFiles, MissingFile) {
  const std::string path = (dir_ / "absent.yaml").string();
  EXPECT_EQ(testing::loadingSays(path), path + ": error: cannot open the scene file: No such file or directory");
}

TEST_F(SceneFiles, DirectoryIsNotAScene) {
  EXPECT_EQ(testing::loadingSays(dir_.string()), dir_.string() + ": error: this is a directory, not a scene file");
}

TEST_F(SceneFiles, EmptyFile) {
  const std::string path = write("# nothing yet\n");
  EXPECT_EQ(testing::loadingSays(path), path + ": error: the file is empty; a scene needs at least 'name' and 'line'");
}

// --- Suggestions.

TEST(Suggest, EditDistanceCountsSwapsAsOne) {
  EXPECT_EQ(editDistance("heigth", "height"), 1);
  EXPECT_EQ(editDistance("", "abc"), 3);
  EXPECT_EQ(editDistance("Depth_M", "depth_m"), 0);
}

TEST(Suggest, OffersOnlyCloseKeys) {
  const std::vector<std::string_view> keys{"length_m", "diameter_m", "mass_per_length_kg_m", "damping_Ns"};
  EXPECT_EQ(closestMatch("lenght", keys), "length_m");
  EXPECT_EQ(closestMatch("damping", keys), "damping_Ns");
  EXPECT_EQ(closestMatch("colour", keys), std::nullopt);
}

// --- The shipped scenes.

const char* const kShippedScenes[] = {"scenes/paper.yaml", "scenes/table1_h2_u030.yaml", "scenes/table1_h1_u030.yaml",
                                      "scenes/table1_h1_u015.yaml", "scenes/linear_wire.yaml", "scenes/storm.yaml",
                                      "scenes/record.yaml"};

// Every scalar the file writes has the same value at the same path of the JSON.
void expectSameValues(const YAML::Node& yaml, const nlohmann::json& json, const std::string& path) {
  if (yaml.IsMap()) {
    ASSERT_TRUE(json.is_object()) << path;
    for (const auto& pair : yaml) {
      const std::string key = pair.first.Scalar();
      ASSERT_TRUE(json.contains(key)) << path << "." << key;
      expectSameValues(pair.second, json.at(key), path + "." + key);
    }
  } else if (yaml.IsSequence()) {
    ASSERT_TRUE(json.is_array()) << path;
    ASSERT_EQ(json.size(), yaml.size()) << path;
    for (size_t i = 0; i < yaml.size(); ++i) expectSameValues(yaml[i], json.at(i), path + "[" + std::to_string(i) + "]");
  } else if (json.is_number()) {
    const std::string& text = yaml.Scalar();
    double written = 0.0;
    std::from_chars(text.data(), text.data() + text.size(), written);
    EXPECT_EQ(json.get<double>(), written) << path;
  } else if (json.is_boolean()) {
    EXPECT_EQ(json.get<bool>() ? "true" : "false", yaml.Scalar()) << path;
  } else {
    EXPECT_EQ(json.get<std::string>(), yaml.Scalar()) << path;
  }
}

class ShippedScene : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedScene, LoadsAndRoundTripsThroughJson) {
  const SceneDef scene = loadScene(GetParam());
  const nlohmann::json json = sceneToJson(scene);
  expectSameValues(YAML::LoadFile(GetParam()), json, "");
  EXPECT_EQ(json.at("name"), scene.name);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedScene, ::testing::ValuesIn(kShippedScenes), [](const auto& test) {
  std::string name = fs::path(test.param).stem().string();
  for (char& c : name)
    if (c == '.' || c == '-') c = '_';
  return name;
});

TEST(ShippedScenes, PaperSceneHasTheModelTable) {
  const SceneDef scene = loadScene("scenes/paper.yaml");
  const ModelDef& m = scene.model;
  EXPECT_EQ(m.water.depth_m, 60.0);
  EXPECT_EQ(m.waves.height_m, 1.0);
  EXPECT_EQ(m.waves.period_s, 10.0);
  EXPECT_EQ(m.current.speed_m_s, 0.30);
  EXPECT_EQ(m.seabed.stiffness_N_m, 1.0e5);
  EXPECT_EQ(m.buoy.mass_kg, 300.0);
  EXPECT_EQ(m.buoy.diameter_m, 1.0);
  EXPECT_EQ(m.buoy.height_m, 4.0);
  ASSERT_EQ(m.line.segments.size(), 1u);
  const SegmentDef& rope = m.line.segments[0];
  EXPECT_EQ(rope.law, TensionLaw::Synthetic);
  EXPECT_EQ(rope.length_m, 80.0);
  EXPECT_EQ(rope.diameter_m, 0.036);
  EXPECT_EQ(rope.mass_per_length_kg_m, 0.60);
  EXPECT_EQ(rope.specific_gravity, 0.89);
  EXPECT_EQ(rope.breaking_strength_N, 1.0e5);
  EXPECT_EQ(rope.damping_Ns, 1000.0);
  ASSERT_EQ(m.line.clumps.size(), 1u);
  EXPECT_EQ(m.line.clumps[0].at_m, 22.0);
  EXPECT_EQ(m.line.clumps[0].mass_kg, 54.0);
  EXPECT_EQ(m.line.elements, 40);
  EXPECT_EQ(scene.simulation.integrator.method, IntegratorMethod::Bdf2);
  EXPECT_EQ(scene.video.width, 1280);
}

TEST(ShippedScenes, TableOneCasesDifferOnlyInWavesAndCurrent) {
  const SceneDef paper = loadScene("scenes/paper.yaml");
  for (const char* file : {"scenes/table1_h2_u030.yaml", "scenes/table1_h1_u030.yaml", "scenes/table1_h1_u015.yaml"}) {
    nlohmann::json model = sceneToJson(loadScene(file));
    nlohmann::json reference = sceneToJson(paper);
    for (nlohmann::json* j : {&model, &reference})
      for (const char* key : {"name", "description", "waves", "current", "simulation", "video", "camera"}) j->erase(key);
    EXPECT_EQ(model, reference) << file;
  }
}

}  // namespace
}  // namespace buoysim
