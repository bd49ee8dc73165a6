// A spar's lantern character, buoy.light.character (core/body/light_character.hpp): read from
// the scene and from --set, refused at its line and column with what was expected, fixed by
// default, and written back to the scene's JSON as given.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/model/model.hpp"
#include "scene/scene_loader.hpp"
#include "scene_test_dir.hpp"

namespace buoysim {
namespace {

// scenes/spar.yaml's hull on a fixed anchor, with `light` on line 12.
std::string sparScene(const std::string& light) {
  return "name: t\n"
         "buoy:\n"
         "  model: spar\n"
         "  mass_kg: 1000\n"
         "  cylinders:\n"
         "    - {length_m: 4.0, diameter_m: 0.35}\n"
         "    - {length_m: 1.6, diameter_m: 1.2}\n"
         "    - {length_m: 3.4, diameter_m: 0.30}\n"
         "  centre_of_mass_m: 1.8\n"
         "  radius_of_gyration_m: 2.2\n"
         "  yaw_radius_of_gyration_m: 0.30\n"
         "  light: " + light + "\n"
         "line:\n"
         "  segments: [{type: chain, length_m: 100, diameter_m: 0.0302, mass_per_length_kg_m: 5.6, "
         "axial_stiffness_N: 2.19e7}]\n";
}

class LightScene : public testing::SceneDirectoryTest {
 protected:
  LightScene() : SceneDirectoryTest("buoysim_light_scene_") {}
  // Loads the spar scene with this light; the error text, or "loaded".
  std::string errorsOf(const std::string& light, const std::vector<std::string>& overrides = {}) {
    write(sparScene(light), "scene.yaml");
    try {
      loaded_ = loadScene(scenePath(), overrides);
    } catch (const SceneError& error) {
      return error.what();
    }
    return "loaded";
  }

  SceneDef loaded_;
};

TEST_F(LightScene, ReadsTheCharacterIntoTheModel) {
  ASSERT_EQ(errorsOf("{height_m: 9.2, character: Fl(2) 10s}"), "loaded");
  EXPECT_EQ(loaded_.model.buoy.light.character, "Fl(2) 10s");
  const Model model(loaded_.model);
  EXPECT_EQ(model.spar.lightCharacter.period_s(), 10.0);
  EXPECT_TRUE(model.spar.lightCharacter.isOn(0.25));
  EXPECT_FALSE(model.spar.lightCharacter.isOn(0.75));
  EXPECT_TRUE(model.spar.lightCharacter.isOn(1.75));
}

TEST_F(LightScene, FixedByDefault) {
  ASSERT_EQ(errorsOf("{height_m: 9.2}"), "loaded");
  EXPECT_EQ(loaded_.model.buoy.light.character, "F");
  EXPECT_TRUE(Model(loaded_.model).spar.lightCharacter.fixed());
}

TEST_F(LightScene, RefusedAtItsLineAndColumnWithWhatWasExpected) {
  // Column 37: the value after "  light: {height_m: 9.2, character: ".
  EXPECT_EQ(errorsOf("{height_m: 9.2, character: Fl(2) 3s}"),
            scenePath() + ":12:37: error: buoy.light.character: 'Fl(2) 3s': its 2 flashes of 0.5 s with 1 s between "
                          "them take 2 s, and the eclipse after them must be at least 2 s (twice the longest interval "
                          "among them): expected a period of at least 4 s, found 3 s");
  EXPECT_EQ(errorsOf("{height_m: 9.2, character: blinking}"),
            scenePath() + ":12:37: error: buoy.light.character: expected a light character in IALA notation: F, Fl "
                          "T, Fl(n) T, LFl T, Q, Q(n) T, VQ, VQ(n) T, Iso T, Oc T, Oc(n) T or Mo(X) T, with n from 1 "
                          "to 9, X a letter and T the period in seconds ('Fl(2) 10s'), found 'blinking' ('blinking' is "
                          "none of the classes F, Fl, LFl, Q, VQ, Iso, Oc and Mo)");
  EXPECT_EQ(errorsOf("{height_m: 9.2, character: 5}"),
            scenePath() + ":12:37: error: buoy.light.character: expected a light character in IALA notation: F, Fl "
                          "T, Fl(n) T, LFl T, Q, Q(n) T, VQ, VQ(n) T, Iso T, Oc T, Oc(n) T or Mo(X) T, with n from 1 "
                          "to 9, X a letter and T the period in seconds ('Fl(2) 10s'), found '5' (it does not start "
                          "with a class (F, Fl, LFl, Q, VQ, Iso, Oc or Mo))");
}

TEST_F(LightScene, OverriddenAndRefusedWhereItWasGiven) {
  ASSERT_EQ(errorsOf("{height_m: 9.2}", {"buoy.light.character=Mo(A) 6s"}), "loaded");
  EXPECT_EQ(loaded_.model.buoy.light.character, "Mo(A) 6s");
  EXPECT_EQ(errorsOf("{height_m: 9.2}", {"buoy.light.character=Oc 2s"}),
            "--set buoy.light.character=Oc 2s: error: buoy.light.character: 'Oc 2s': its eclipse of 1 s needs light of "
            "at least 2 s after it (twice its length): expected a period of at least 3 s, found 2 s");
}

TEST_F(LightScene, WrittenToTheScenesJsonAsGiven) {
  ASSERT_EQ(errorsOf("{height_m: 9.2, character: Iso 4s}"), "loaded");
  const nlohmann::json json = sceneToJson(loaded_);
  EXPECT_EQ(json.at("buoy").at("light").at("character"), "Iso 4s");
  // And read back from it, as a scene written from that JSON would be.
  ASSERT_EQ(errorsOf("{height_m: 9.2, character: " + json.at("buoy").at("light").at("character").get<std::string>() +
                     "}"),
            "loaded");
  EXPECT_EQ(loaded_.model.buoy.light.character, "Iso 4s");
}

}  // namespace
}  // namespace buoysim
