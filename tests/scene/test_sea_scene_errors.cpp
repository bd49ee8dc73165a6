// The irregular-sea keys of a scene (scenes/README.md, `waves`): which apply to which type,
// their ranges, and the data files of 'spectrum' and 'record' seas with errors at the data
// file's line and column.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "scene/scene_loader.hpp"
#include "scene_test_dir.hpp"

namespace buoysim {
namespace {

class SeaScene : public testing::SceneDirectoryTest {
 protected:
  SeaScene() : SceneDirectoryTest("buoysim_sea_scene_") {}
  // A scene whose waves section is `waves`; returns the error text, or "loaded".
  std::string errorsOf(const std::string& waves) const {
    return testing::loadingSays(
        write("name: t\nwaves: " + waves + "\nline:\n  segments: [{type: synthetic, length_m: 80}]\n"));
  }
};

TEST_F(SeaScene, AJonswapSeaLoads) {
  EXPECT_EQ(errorsOf("{type: jonswap, height_m: 3, period_s: 9, peak_enhancement: 3.3, spreading: 8, components: 50, "
                     "seed: 4, kinematics: clamp, kinematics_grid: true, frequency_min_Hz: 0.05, frequency_max_Hz: 0.4}"),
            "loaded");
}

TEST_F(SeaScene, KeysThatDoNotApplyToTheTypeAreErrors) {
  EXPECT_EQ(errorsOf("{type: airy, spreading: 4}"),
            scenePath() + ":2:21: error: key 'spreading' does not apply in waves: a regular 'airy' wave has one height, "
                          "period and direction");
  EXPECT_EQ(errorsOf("{type: airy, kinematics: wheeler}"),
            scenePath() + ":2:21: error: key 'kinematics' does not apply in waves: a regular 'airy' wave evaluates its "
                          "kinematics at max(Z, 0)");
  EXPECT_EQ(errorsOf("{type: airy, kinematics_grid: true}"),
            scenePath() + ":2:21: error: key 'kinematics_grid' does not apply in waves: a regular 'airy' wave is one "
                          "component, summed exactly");
  EXPECT_EQ(errorsOf("{type: jonswap, kinematics_grid: 3}"),
            scenePath() + ":2:41: error: waves.kinematics_grid: expected true or false, found '3'");
  EXPECT_NE(errorsOf("{type: record, file: x.csv, seed: 3}").find(":2:36: error: key 'seed' does not apply in waves: a "
                                                                   "record has no random draws"),
            std::string::npos);
  EXPECT_NE(errorsOf("{type: spectrum, file: s.csv, height_m: 2}").find("a 'spectrum' or 'record' sea takes its height"),
            std::string::npos);
}

TEST_F(SeaScene, RangesAreChecked) {
  EXPECT_EQ(errorsOf("{type: jonswap, spreading: -1}"),
            scenePath() + ":2:35: error: waves.spreading: expected s from 0 (long-crested) to 1000, found -1");
  EXPECT_EQ(errorsOf("{type: jonswap, components: 0}"),
            scenePath() + ":2:36: error: waves.components: expected 1 to 10000 components, found 0");
  EXPECT_EQ(errorsOf("{type: jonswap, peak_enhancement: 0.5}"),
            scenePath() + ":2:42: error: waves.peak_enhancement: expected gamma from 1 (Pierson-Moskowitz) to 20, found 0.5");
  EXPECT_EQ(errorsOf("{type: jonswap, seed: -2}"), scenePath() + ":2:30: error: waves.seed: expected a seed >= 0, found -2");
  EXPECT_EQ(errorsOf("{type: jonswap, frequency_min_Hz: 0.3, frequency_max_Hz: 0.2}"),
            scenePath() + ":2:65: error: waves.frequency_max_Hz: expected frequency_max_Hz > frequency_min_Hz = 0.3 "
                          "(0 = automatic), found 0.2");
  EXPECT_EQ(errorsOf("{type: jonswap, kinematics: stretch}"),
            scenePath() + ":2:36: error: waves.kinematics: expected one of wheeler, clamp, found 'stretch'");
  write("frequency,density\nHz,m^2/Hz\n0.05,0\n0.1,2.0\n0.4,0\n", "s.csv");
  EXPECT_NE(errorsOf("{type: spectrum, file: s.csv, frequency_min_Hz: 1, frequency_max_Hz: 2}").find("hold no energy"),
            std::string::npos);
}

TEST_F(SeaScene, ASpectrumFileIsReadRelativeToTheScene) {
  write("# a table\nfrequency,density\nHz,m^2/Hz\n0.05,0\n0.1,2.0\n0.2,0.5\n0.4,0\n", "data/s.csv");
  EXPECT_EQ(errorsOf("{type: spectrum, file: data/s.csv, components: 30}"), "loaded");
}

TEST_F(SeaScene, DataFileErrorsNameTheFileLineAndColumn) {
  write("frequency,density\nHz,m^2/Hz\n0.05,0\n0.1,2,0\n0.2,x5\n0.05,1\n", "data/s.csv");
  const std::string data = dataPath("s.csv");
  EXPECT_EQ(errorsOf("{type: spectrum, file: data/s.csv}"),
            data + ":4:1: error: expected 2 comma-separated columns, found 3\n" + data +
                ":5:5: error: expected a finite number, found 'x5'\n" + data +
                ":6:1: error: expected a frequency above the previous row's 0.05, found 0.05");
  write("time,elevation\ns,mm\n0,1\n", "data/r.csv");
  EXPECT_EQ(errorsOf("{type: record, file: data/r.csv}"),
            dataPath("r.csv") + ":2:3: error: expected the units line 's,m', found 'mm' in column 2");
  EXPECT_EQ(errorsOf("{type: record, file: data/missing.csv}"),
            scenePath() + ":2:29: error: waves.file: cannot open '" + dataPath("missing.csv") +
                "' (relative to the scene file's folder): No such file or directory");
}

TEST_F(SeaScene, ARecordNeedsAConstantStep) {
  std::string record = "time,elevation\ns,m\n";
  for (int i = 0; i < 10; ++i) record += std::to_string(i == 6 ? 6.3 : 1.0 * i) + "," + std::to_string(0.1 * (i % 3)) + "\n";
  write(record, "data/r.csv");
  const std::string errors = errorsOf("{type: record, file: data/r.csv}");
  EXPECT_EQ(errors, dataPath("r.csv") + ":9:1: error: expected time 6 s (a constant step of 1 s), found 6.3");
}

}  // namespace
}  // namespace buoysim
