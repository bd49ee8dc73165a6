// The keys of a prescribed top and of Morison segments (scenes/README.md, `top`, `line`):
// which apply to which motion and drag model, their checks, and the motion table's CSV with
// errors at the data file's line and column.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "scene/scene_loader.hpp"
#include "scene_test_dir.hpp"

namespace buoysim {
namespace {

class TopScene : public testing::SceneDirectoryTest {
 protected:
  TopScene() : SceneDirectoryTest("buoysim_top_scene_") {}
  // A scene with this top (line 2) and segment (line 4); returns the error text, or "loaded".
  std::string errorsOf(const std::string& top, const std::string& segment = "{type: wire, length_m: 70, "
                                                                             "axial_stiffness_N: 2e5}") const {
    write("name: t\ntop: " + top + "\nline:\n  segments: [" + segment + "]\n", "scene.yaml");
    try {
      loaded_ = loadScene(scenePath());
    } catch (const SceneError& error) {
      return error.what();
    }
    return "loaded";
  }

  mutable SceneDef loaded_;
};

TEST_F(TopScene, MotionsLoadWithTheirKeys) {
  EXPECT_EQ(errorsOf("{type: prescribed, motion: sinusoid, mean_x_m: 30, x: {amplitude_m: 1, period_s: 8, "
                     "phase_deg: 90}}"),
            "loaded");
  EXPECT_EQ(loaded_.model.top.x.phase_deg, 90.0);
  EXPECT_EQ(errorsOf("{type: prescribed, motion: airy_particle, mean_x_m: 30}"), "loaded");
  EXPECT_EQ(errorsOf("{type: buoy}"), "loaded");
}

TEST_F(TopScene, KeysThatDoNotApplyAreErrors) {
  EXPECT_EQ(errorsOf("{type: buoy, mean_x_m: 3}"),
            scenePath() + ":2:19: error: key 'mean_x_m' does not apply in top: a 'buoy' top moves freely; the motion "
                          "keys are for 'type: prescribed'");
  EXPECT_EQ(errorsOf("{type: prescribed, motion: airy_particle, ramp_s: 5}"),
            scenePath() + ":2:48: error: key 'ramp_s' does not apply in top: an 'airy_particle' top follows the "
                          "water, ramped in with the waves (waves.ramp_s)");
  EXPECT_EQ(errorsOf("{type: prescribed, motion: sinusoid, mean_x_m: 3, wobble: 1}"),
            scenePath() + ":2:56: error: unknown key 'wobble' in top (expected one of: type, motion, mean_x_m, "
                          "mean_y_m, mean_z_m, x, y, z, file, ramp_s)");
  EXPECT_EQ(errorsOf("{type: prescribed, motion: sinusiod}"),
            scenePath() + ":2:33: error: top.motion: expected one of sinusoid, airy_particle, table, found 'sinusiod' "
                          "(did you mean 'sinusoid'?)");
  EXPECT_EQ(errorsOf("{type: prescribed}", "{type: wire, length_m: 70, axial_stiffness_N: 2e5, drag_axial: 0.01}"),
            scenePath() + ":4:65: error: key 'drag_axial' does not apply in line.segments[0]: it is a coefficient of "
                          "'drag_model: morison'");
  EXPECT_EQ(errorsOf("{type: prescribed}",
                     "{type: wire, length_m: 70, axial_stiffness_N: 2e5, drag_model: morison, added_mass: 1}"),
            scenePath() + ":4:86: error: key 'added_mass' does not apply in line.segments[0]: a 'morison' segment "
                          "takes added_mass_normal and added_mass_axial");
}

// When the internal damping acts: the paper's law by default, MoorDyn's on request, nothing else.
TEST_F(TopScene, DampingActsTakesItsTwoWords) {
  EXPECT_EQ(errorsOf("{type: buoy}"), "loaded");
  EXPECT_EQ(loaded_.model.line.segments[0].damping_acts, DampingActs::WhileTaut);
  EXPECT_EQ(errorsOf("{type: buoy}", "{type: synthetic, length_m: 80, damping_acts: always}"), "loaded");
  EXPECT_EQ(loaded_.model.line.segments[0].damping_acts, DampingActs::Always);
  EXPECT_EQ(errorsOf("{type: buoy}", "{type: wire, length_m: 70, axial_stiffness_N: 2e5, damping_acts: alway}"),
            scenePath() + ":4:79: error: line.segments[0].damping_acts: expected one of while_taut, always, found "
                          "'alway' (did you mean 'always'?)");
}

TEST_F(TopScene, ValuesAreChecked) {
  EXPECT_EQ(errorsOf("{type: prescribed, mean_z_m: 70, x: {amplitude_m: -1}}"),
            scenePath() + ":2:35: error: top.mean_z_m: the top's mean depth 70 m is at or below the seabed "
                          "(water.depth_m = 60 m); expected Z < 60\n" +
                scenePath() + ":2:56: error: top.x.amplitude_m: expected an amplitude >= 0, found -1");
  write("name: t\nwaves: {type: none}\ntop: {type: prescribed, motion: airy_particle}\nline:\n  segments: [{type: "
        "wire, length_m: 70, axial_stiffness_N: 2e5}]\n",
        "scene.yaml");
  try {
    loadScene(scenePath());
    ADD_FAILURE() << "an airy_particle top without a regular wave loaded";
  } catch (const SceneError& error) {
    EXPECT_EQ(std::string(error.what()),
              scenePath() + ":3:33: error: top.motion: an 'airy_particle' top follows the particle of a regular wave: "
                            "expected waves.type 'airy', found 'none'");
  }
}

TEST_F(TopScene, MotionTableIsReadWithOrWithoutVelocities) {
  write("# a track\ntime,x,y,z_down\ns,m,m,m\n0,34,0,0\n1,34.1,0,0\n2,34.2,0,0.1\n3,34.1,0,0\n", "data/track.csv");
  EXPECT_EQ(errorsOf("{type: prescribed, motion: table, file: data/track.csv}"), "loaded");
  EXPECT_EQ(loaded_.model.top.table.time_s.size(), 4u);
  EXPECT_TRUE(loaded_.model.top.table.velocity_m_s.empty());
  write("time,x,y,z_down,vx,vy,vz_down\ns,m,m,m,m/s,m/s,m/s\n0,34,0,0,0,0,0\n1,34.1,0,0,0.1,0,0\n", "data/v.csv");
  EXPECT_EQ(errorsOf("{type: prescribed, motion: table, file: data/v.csv}"), "loaded");
  EXPECT_DOUBLE_EQ(loaded_.model.top.table.velocity_m_s[1].x(), 0.1);
}

TEST_F(TopScene, MotionTableErrorsNameTheFileLineAndColumn) {
  write("time,x,y,z_down\ns,m,m,m\n0,34,0,0\n1,34.1,0\n2,3x,0,0\n0,34,0,0\n", "data/bad.csv");
  const std::string data = dataPath("bad.csv");
  EXPECT_EQ(errorsOf("{type: prescribed, motion: table, file: data/bad.csv}"),
            data + ":4:1: error: expected 4 comma-separated columns, found 3\n" + data +
                ":5:3: error: expected a finite number, found '3x'\n" + data +
                ":6:1: error: expected a time above the previous row's 0, found 0");
  write("time,x,y,z\ns,m,m,m\n", "data/header.csv");
  EXPECT_EQ(errorsOf("{type: prescribed, motion: table, file: data/header.csv}"),
            dataPath("header.csv") + ":1:10: error: expected the header line 'time,x,y,z_down', found 'z' in column 4");
  write("time,x\ns,m\n", "data/narrow.csv");
  EXPECT_EQ(errorsOf("{type: prescribed, motion: table, file: data/narrow.csv}"),
            dataPath("narrow.csv") + ":1:1: error: expected 4 or 7 comma-separated columns, found 2");
  write("time,x,y,z_down\ns,m,m,m\n0,34,0,0\n1,34,0,0\n", "data/short.csv");
  EXPECT_EQ(errorsOf("{type: prescribed, motion: table, file: data/short.csv}"),
            scenePath() + ":2:46: error: top.file: the motion table has 2 rows; expected at least 4 (without "
                          "velocities, for the Akima spline)");
  EXPECT_EQ(errorsOf("{type: prescribed, motion: table, file: data/none.csv}"),
            scenePath() + ":2:46: error: top.file: cannot open '" + dataPath("none.csv") +
                "' (relative to the scene file's folder): No such file or directory");
}

}  // namespace
}  // namespace buoysim
