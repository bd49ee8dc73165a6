// Sweep files: the grid they describe, and every problem reported at its line and column.
#include <gtest/gtest.h>

#include <fstream>

#include "study/sweep_file.hpp"
#include "scene/scene_error.hpp"
#include "sweep_fixture.hpp"

namespace buoysim::study {
namespace {

using test::scratchDir;
using test::writeSweepFile;

// The message of the SceneError loading path throws; fails the test if none is thrown.
std::string errorOf(const std::filesystem::path& path) {
  try {
    loadSweep(path.string());
  } catch (const SceneError& error) {
    return error.what();
  }
  ADD_FAILURE() << path << " loaded without an error";
  return {};
}

TEST(SweepFile, TwoAxesMakeAFullGridWithTheFirstVaryingSlowest) {
  const auto dir = scratchDir("grid");
  const SweepDef sweep = loadSweep(
      writeSweepFile(dir, "set: {simulation.duration_s: 50, simulation.analysis_start_s: 10}\nvary:\n  current.speed_m_s: [0.5, 1.0]\n"
                          "  waves.height_m: [1, 2, 3]\n")
          .string());
  ASSERT_EQ(sweep.runs.size(), 6u);
  ASSERT_EQ(sweep.axes.size(), 2u);
  EXPECT_EQ(sweep.runs[1].id, "run_001");
  EXPECT_EQ(sweep.runs[1].values, (std::vector<double>{0.5, 2.0}));
  EXPECT_EQ(sweep.runs[4].values, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(sweep.runs[4].scene.model.current.speed_m_s, 1.0);
  EXPECT_EQ(sweep.runs[4].scene.model.waves.height_m, 2.0);
  EXPECT_EQ(sweep.runs[4].scene.simulation.duration_s, 50.0);
  EXPECT_EQ(unitOfKeyPath("current.speed_m_s"), "m/s");
  EXPECT_EQ(unitOfKeyPath("waves.height_m"), "m");
  EXPECT_EQ(unitOfKeyPath("line.elements"), "-");
}

TEST(SweepFile, SceneIsRelativeToTheSweepFile) {
  const SweepDef sweep = loadSweep("scenes/fig7_current.sweep.yaml");
  EXPECT_EQ(sweep.scenePath, "scenes/paper.yaml");
  ASSERT_EQ(sweep.runs.size(), 6u);
  EXPECT_EQ(sweep.runs.back().scene.model.current.speed_m_s, 3.0);
  EXPECT_EQ(sweep.runs.back().scene.model.waves.height_m, 1.0);
}

TEST(SweepFile, UnknownKeyInAKeyPathHasLineColumnAndSuggestion) {
  const auto dir = scratchDir("unknown_key");
  const std::string message = errorOf(writeSweepFile(dir, "vary:\n  current.sped_m_s: [0.5, 1.0]\n"));
  EXPECT_NE(message.find("test.sweep.yaml:4:3: error: unknown key 'sped_m_s' in current (did you mean "
                         "'speed_m_s'?)"),
            std::string::npos)
      << message;
}

TEST(SweepFile, BadValueIsReportedAtTheValue) {
  const auto dir = scratchDir("bad_value");
  const std::string message = errorOf(writeSweepFile(dir, "vary:\n  current.speed_m_s: [0.5, 1,5x]\n"));
  EXPECT_NE(message.find("test.sweep.yaml:4:30: error: vary.current.speed_m_s: expected a number"), std::string::npos)
      << message;
}

TEST(SweepFile, UnknownTopLevelKeyAndMissingVary) {
  const auto dir = scratchDir("top_level");
  const std::string message = errorOf(writeSweepFile(dir, "vray:\n  current.speed_m_s: [0.5]\n"));
  EXPECT_NE(message.find("test.sweep.yaml:3:1: error: unknown key 'vray' at the top level of a sweep (did you "
                         "mean 'vary'?)"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("missing required key 'vary'"), std::string::npos) << message;
}

TEST(SweepFile, InvalidValueFromValidationPointsAtTheSweepFile) {
  const auto dir = scratchDir("validation");
  const std::string message = errorOf(writeSweepFile(dir, "set:\n  waves.period_s: -5\nvary:\n  current.speed_m_s: [0.5]\n"));
  EXPECT_NE(message.find("test.sweep.yaml:4:"), std::string::npos) << message;
}

// A sweep's `set` that makes the scene's sinker a fixed anchor leaves the scene file's
// sinker keys meaningless: each is refused where the scene file wrote its value, as after a
// --set.
TEST(SweepFile, SetThatLeavesTheScenesKeysMeaninglessIsRefusedAtThem) {
  const auto dir = scratchDir("keys_no_longer_apply");
  const std::filesystem::path path = dir / "test.sweep.yaml";
  const std::string scene = std::filesystem::absolute("scenes/sinker_storm.yaml").string();
  std::ofstream(path) << "name: test_sweep\nscene: " << scene
                      << "\nset:\n  anchor.type: fixed\nvary:\n  current.speed_m_s: [0.5, 1.0]\n";
  const std::string message = errorOf(path);
  const std::string why = " does not apply in anchor once the sweep's set and vary are applied: a 'fixed' anchor is "
                          "a point; the block's keys are for 'type: sinker'";
  EXPECT_NE(message.find(scene + ":50:12: error: key 'mass_kg'" + why), std::string::npos) << message;
  EXPECT_NE(message.find(scene + ":52:13: error: key 'friction'" + why), std::string::npos) << message;
  // Once per place, not once per run.
  EXPECT_EQ(message.find(scene + ":50:12:"), message.rfind(scene + ":50:12:")) << message;
}

TEST(SweepFile, DuplicateKeyPathIsRefusedAtItsSecondPlace) {
  const auto dir = scratchDir("duplicate");
  const std::string message =
      errorOf(writeSweepFile(dir, "vary:\n  current.speed_m_s: [0.5]\n  current.speed_m_s: [1.0]\n"));
  EXPECT_NE(message.find("test.sweep.yaml:5:3: error: duplicate key 'current.speed_m_s' in vary (first given at 4:3)"),
            std::string::npos)
      << message;
}

TEST(SweepFile, YamlSyntaxErrorHasLineColumn) {
  const auto dir = scratchDir("syntax");
  const std::string message = errorOf(writeSweepFile(dir, "vary: {current.speed_m_s: [0.5, 1.0}\n"));
  EXPECT_NE(message.find("test.sweep.yaml:3:"), std::string::npos) << message;
  EXPECT_NE(message.find("invalid YAML"), std::string::npos) << message;
}

}  // namespace
}  // namespace buoysim::study
