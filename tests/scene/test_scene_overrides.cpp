// The --set overrides of a scene file: a leaf, a list and a section replaced; each kind of
// mistake refused with its message; a value validated where it was given; and a --set that
// leaves the file's keys meaningless refused at them.
#include <gtest/gtest.h>

#include <string>

#include "scene/scene_loader.hpp"
#include "scene_test_dir.hpp"

namespace buoysim {
namespace {

using testing::loadingSays;

class SceneOverrides : public testing::SceneDirectoryTest {
 protected:
  SceneOverrides() : SceneDirectoryTest("buoysim_scene_overrides_") {}
};

// A valid scene to override.
const char* const kValidScene = R"(name: test
water: {depth_m: 60}
line:
  segments:
    - {type: synthetic, length_m: 80}
  clumps:
    - {at_m: 22, mass_kg: 54}
)";

TEST_F(SceneOverrides, ChangesALeaf) {
  const SceneDef scene =
      loadScene(write(kValidScene), {"waves.height_m=2", "line.segments[0].damping_Ns=500", "name=other"});
  EXPECT_EQ(scene.model.waves.height_m, 2.0);
  EXPECT_EQ(scene.model.line.segments[0].damping_Ns, 500.0);
  EXPECT_EQ(scene.name, "other");
}

TEST_F(SceneOverrides, ReplacesAListAndUpdatesASection) {
  const SceneDef scene = loadScene(write(kValidScene), {"line.clumps=[]", "waves={type: none, period_s: 8}"});
  EXPECT_TRUE(scene.model.line.clumps.empty());
  EXPECT_EQ(scene.model.waves.type, WaveType::None);
  EXPECT_EQ(scene.model.waves.period_s, 8.0);
  EXPECT_EQ(scene.model.waves.height_m, WaveDef{}.height_m);  // not named: kept
}

TEST_F(SceneOverrides, UnknownKey) {
  EXPECT_EQ(loadingSays(write(kValidScene), {"waves.heigth_m=2"}),
            "--set waves.heigth_m=2: error: unknown key 'heigth_m' in waves (did you mean 'height_m'?)");
}

TEST_F(SceneOverrides, BadValue) {
  EXPECT_EQ(loadingSays(write(kValidScene), {"waves.height_m=1,5"}),
            "--set waves.height_m=1,5: error: waves.height_m: expected a number, found '1,5' (the decimal "
            "separator is '.')");
}

TEST_F(SceneOverrides, IndexOutOfRange) {
  EXPECT_EQ(loadingSays(write(kValidScene), {"line.segments[1].length_m=5"}),
            "--set line.segments[1].length_m=5: error: index 1 is out of range: line.segments has 1 entry");
}

TEST_F(SceneOverrides, Malformed) {
  const std::string path = write(kValidScene);
  EXPECT_EQ(loadingSays(path, {"waves.height_m"}),
            "--set waves.height_m: error: expected key.path=value, e.g. --set waves.height_m=2");
  EXPECT_EQ(loadingSays(path, {"waves..height_m=2"}),
            "--set waves..height_m=2: error: malformed key path: expected a key at character 7");
  EXPECT_EQ(loadingSays(path, {"line.segments.length_m=5"}),
            "--set line.segments.length_m=5: error: line.segments is a list: choose an entry with [i], e.g. "
            "line.segments[0]");
  EXPECT_EQ(loadingSays(path, {"waves.height_m.x=5"}),
            "--set waves.height_m.x=5: error: waves.height_m is a single value: it has no key 'x'");
  EXPECT_EQ(loadingSays(path, {"waves.height_m=[1"}),
            "--set waves.height_m=[1: error: the value is not valid YAML: end of sequence flow not found");
}

TEST_F(SceneOverrides, WithADuplicateKeyIsRefused) {
  EXPECT_EQ(loadingSays(write(kValidScene), {"waves={height_m: 1, height_m: 2}"}),
            "--set waves={height_m: 1, height_m: 2}: error: duplicate key 'height_m' in waves");
  EXPECT_EQ(loadingSays(write(kValidScene), {"line.segments=[{type: chain, type: wire, length_m: 80}]"}),
            "--set line.segments=[{type: chain, type: wire, length_m: 80}]: error: duplicate key 'type' in "
            "line.segments[0]");
}

TEST_F(SceneOverrides, IsValidatedWhereItWasGiven) {
  EXPECT_EQ(loadingSays(write(kValidScene), {"line.clumps[0].at_m=100"}),
            "--set line.clumps[0].at_m=100: error: line.clumps[0].at_m: the clump at 100 m is beyond the end of "
            "the line, which is 80 m long; expected 0 <= at_m < 80");
}

// A section the file does not have, made by --set: its problems are placed at that --set.
TEST_F(SceneOverrides, OneThatMakesASinkerIsValidatedWhereItWasGiven) {
  EXPECT_EQ(loadingSays(write(kValidScene), {"anchor.type=sinker"}),
            "--set anchor.type=sinker: error: anchor.mass_kg: expected a value > 0, found 0");
  const SceneDef scene = loadScene(write(kValidScene), {"anchor.type=sinker", "anchor.mass_kg=2000", "anchor.friction=0.6"});
  EXPECT_EQ(scene.model.anchor.type, AnchorType::Sinker);
}

TEST_F(SceneOverrides, OfTheLawThenNeedsItsStiffness) {
  const std::string path = write(kValidScene);
  EXPECT_EQ(loadingSays(path, {"line.segments[0].type=chain"}),
            path + ":5:7: error: line.segments[0].axial_stiffness_N: a chain or wire segment needs an axial "
                   "stiffness EA > 0, found 0");
  const SceneDef scene = loadScene(path, {"line.segments[0].type=chain", "line.segments[0].axial_stiffness_N=1e8"});
  EXPECT_EQ(scene.model.line.segments[0].law, TensionLaw::Linear);
  EXPECT_TRUE(scene.model.line.segments[0].chain);
}

// A --set that changes what the file's keys belong to (a sinker made a fixed anchor, a spar
// made the point buoy) leaves them meaningless: each is refused where the file wrote its value,
// as it would be had the file said so itself, and nothing is dropped silently.
TEST_F(SceneOverrides, OneThatLeavesTheFilesKeysMeaninglessIsRefusedAtThem) {
  const std::string sinker = write(R"(name: test
water: {depth_m: 60}
anchor: {type: sinker, mass_kg: 2000, friction: 0.6}
line:
  segments:
    - {type: synthetic, length_m: 80}
)");
  const std::string fixed = " does not apply in anchor once the --set overrides are applied: a 'fixed' anchor is a "
                            "point; the block's keys are for 'type: sinker'";
  EXPECT_EQ(loadingSays(sinker, {"anchor.type=fixed"}), sinker + ":3:33: error: key 'mass_kg'" + fixed + "\n" + sinker +
                                                         ":3:49: error: key 'friction'" + fixed);
  const std::string spar = write(R"(name: test
water: {depth_m: 60}
buoy:
  model: spar
  mass_kg: 1000
  cylinders:
    - {length_m: 4, diameter_m: 0.35}
    - {length_m: 1.6, diameter_m: 1.2}
  centre_of_mass_m: 1.8
  radius_of_gyration_m: 2.2
  yaw_radius_of_gyration_m: 0.3
line:
  segments:
    - {type: synthetic, length_m: 80}
)", "spar.yaml");
  const std::string point = " does not apply in buoy once the --set overrides are applied: this key is for 'model: "
                           "spar'; the point buoy is one cylinder (diameter_m, height_m)";
  EXPECT_EQ(loadingSays(spar, {"buoy.model=point"}),
            spar + ":7:5: error: key 'cylinders'" + point + "\n" + spar + ":9:21: error: key 'centre_of_mass_m'" + point +
                "\n" + spar + ":10:25: error: key 'radius_of_gyration_m'" + point + "\n" + spar +
                ":11:29: error: key 'yaw_radius_of_gyration_m'" + point);
  EXPECT_EQ(loadingSays(spar), "loaded");
}

}  // namespace
}  // namespace buoysim
