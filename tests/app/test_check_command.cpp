// `buoysim check`: every resolved parameter with its unit and origin, exit 0 for a valid
// scene and 2 for a bad one, nothing written; and the table behind it.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "study/scene_parameters.hpp"
#include "process_runner.hpp"
#include "scene/scene_loader.hpp"

namespace buoysim::app {
using study::ParameterRow;
using study::sceneParameters;
namespace {

using test::buoysimExecutable;
using test::runProcess;

// The whitespace-separated fields of the table row for keyPath; empty if there is none.
std::vector<std::string> tableRow(const std::string& table, const std::string& keyPath) {
  std::istringstream lines(table);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream fields(line);
    std::vector<std::string> row;
    for (std::string field; fields >> field;) row.push_back(field);
    if (!row.empty() && row[0] == keyPath) return row;
  }
  return {};
}

using Row = std::vector<std::string>;

TEST(CheckCommand, PrintsEachParameterWithItsUnitAndWhereItCameFrom) {
  const auto result = runProcess({buoysimExecutable(), "check", "scenes/linear_wire.yaml", "--set", "waves.height_m=2"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(result.err, "");
  EXPECT_EQ(result.out.rfind("scenes/linear_wire.yaml: valid scene 'linear_wire'", 0), 0u) << result.out;
  EXPECT_EQ(tableRow(result.out, "water.depth_m"), (Row{"water.depth_m", "50", "m", "scenes/linear_wire.yaml:11:20"}));
  EXPECT_EQ(tableRow(result.out, "waves.height_m"), (Row{"waves.height_m", "2", "m", "--set", "waves.height_m=2"}));
  EXPECT_EQ(tableRow(result.out, "buoy.added_mass_kg"), (Row{"buoy.added_mass_kg", "0", "kg", "default"}));
  EXPECT_EQ(tableRow(result.out, "line.segments[0].axial_stiffness_N"),
            (Row{"line.segments[0].axial_stiffness_N", "5000000", "N", "scenes/linear_wire.yaml:26:26"}));
  EXPECT_EQ(tableRow(result.out, "line.segments[0].type"),
            (Row{"line.segments[0].type", "wire", "scenes/linear_wire.yaml:21:13"}));
  // A wire's breaking strength has no default (the synthetic rope's does not apply): listed only when given.
  EXPECT_TRUE(tableRow(result.out, "line.segments[0].breaking_strength_N").empty());
}

// An assessment file is checked as `assess` reads it; its own parameters with their units
// (the years, hours and counts the file's keys name) and where each came from.
TEST(CheckCommand, ListsAnAssessmentFilesParametersWithTheirUnits) {
  const auto result = runProcess({buoysimExecutable(), "check", "scenes/harbour_entrance.assess.yaml"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(result.out.rfind("scenes/harbour_entrance.assess.yaml: valid assessment 'harbour_entrance_assessment' "
                             "of scene 'harbour_entrance'",
                             0),
            0u)
      << result.out;
  EXPECT_EQ(tableRow(result.out, "design_life_years"),
            (Row{"design_life_years", "20", "years", "scenes/harbour_entrance.assess.yaml:30:20"}));
  EXPECT_EQ(tableRow(result.out, "design_storms[0].seeds"),
            (Row{"design_storms[0].seeds", "5", "count", "scenes/harbour_entrance.assess.yaml:85:12"}));
  EXPECT_EQ(tableRow(result.out, "checks.anchor_uplift.tolerance_deg"),
            (Row{"checks.anchor_uplift.tolerance_deg", "1", "deg", "default"}));
  EXPECT_TRUE(tableRow(result.out, "checks.light_tilt.allowed_tilt_deg").empty());  // a check not asked for
}

// A spar's lantern character is a word of the charts' notation, without a unit (like a type).
TEST(CheckCommand, ListsASparsLightCharacterWithoutAUnit) {
  const auto given = runProcess({buoysimExecutable(), "check", "scenes/spar.yaml", "--set", "buoy.light.character=VQ"});
  ASSERT_EQ(given.exitCode, 0) << given.err;
  EXPECT_EQ(tableRow(given.out, "buoy.light.character"),
            (Row{"buoy.light.character", "VQ", "--set", "buoy.light.character=VQ"}));
  const auto fixed = runProcess({buoysimExecutable(), "check", "scenes/spar.yaml"});
  ASSERT_EQ(fixed.exitCode, 0) << fixed.err;
  EXPECT_EQ(tableRow(fixed.out, "buoy.light.character"), (Row{"buoy.light.character", "F", "default"}));
  // The point buoy has no lantern of its own: not listed.
  const auto point = runProcess({buoysimExecutable(), "check", "scenes/paper.yaml"});
  ASSERT_EQ(point.exitCode, 0) << point.err;
  EXPECT_TRUE(tableRow(point.out, "buoy.light.character").empty());
}

TEST(CheckCommand, BadSceneIsExitCode2WithTheErrorOnStderrAndNothingOnStdout) {
  const auto result = runProcess({buoysimExecutable(), "check", "scenes/paper.yaml", "--set", "waves.heigth_m=2"});
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_EQ(result.out, "");
  EXPECT_NE(result.err.find("--set waves.heigth_m=2: error: unknown key 'heigth_m' in waves (did you mean 'height_m'?)"),
            std::string::npos)
      << result.err;
}

TEST(CheckCommand, WritesNoOutputFolder) {
  const auto dir = test::freshTestDirectory();
  const auto result = runProcess({"/bin/sh", "-c", "cd '" + dir.string() + "' && exec " + buoysimExecutable() +
                                                       " check '" + std::filesystem::absolute("scenes/paper.yaml").string() + "'"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(CheckCommand, FullStandardOutputIsARuntimeFailureNotSuccess) {
  test::ProcessOptions options;
  options.stdoutTo = "/dev/full";
  const auto result = runProcess({buoysimExecutable(), "check", "scenes/paper.yaml"}, options);
  EXPECT_EQ(result.exitCode, 1);
  EXPECT_NE(result.err.find("buoysim: error: cannot write to the standard output: No space left on device"),
            std::string::npos)
      << result.err;
}

// --- The table itself, in process.

TEST(SceneParameters, EveryParameterOfTheShippedScenesHasAKnownUnit) {
  for (const char* scene : {"scenes/paper.yaml", "scenes/linear_wire.yaml", "scenes/spar.yaml"}) {
    for (const ParameterRow& row : sceneParameters(loadSceneDetailed(scene)))
      EXPECT_NE(row.unit, "?") << scene << ": " << row.keyPath
                               << " has no unit: add it to kUnitsOfPlainKeys in scene/scene_schema.hpp";
  }
}

// The table and summary.json's "parameters" walk the schema separately: they must agree.
TEST(SceneParameters, ValuesAgreeWithTheSceneAsJson) {
  const LoadedScene loaded = loadSceneDetailed("scenes/paper.yaml");
  const nlohmann::json json = sceneToJson(loaded.scene);
  const std::vector<ParameterRow> rows = sceneParameters(loaded);
  EXPECT_GT(rows.size(), 50u);
  for (const ParameterRow& row : rows) {
    // "line.segments[0].length_m" -> the JSON pointer "/line/segments/0/length_m".
    std::string pointer;
    for (const char c : row.keyPath) {
      if (c == '.' || c == '[') pointer.push_back('/');
      else if (c != ']') pointer.push_back(c);
    }
    pointer.insert(pointer.begin(), '/');
    const nlohmann::json& value = json.at(nlohmann::json::json_pointer(pointer));
    if (value.is_number()) {
      EXPECT_DOUBLE_EQ(std::stod(row.value), value.get<double>()) << row.keyPath;
    } else if (value.is_boolean()) {
      EXPECT_EQ(row.value, value.get<bool>() ? "true" : "false") << row.keyPath;
    } else if (!value.get<std::string>().empty()) {
      EXPECT_EQ(row.value, value.get<std::string>()) << row.keyPath;
    }
  }
}

TEST(SceneParameters, OnlyKeysNotWrittenAreDefaults) {
  const LoadedScene loaded = loadSceneDetailed("scenes/linear_wire.yaml", {"simulation.integrator.max_step_s=0.25"});
  const std::vector<ParameterRow> rows = sceneParameters(loaded);
  const auto row = [&](const std::string& keyPath) {
    const auto found = std::find_if(rows.begin(), rows.end(), [&](const ParameterRow& r) { return r.keyPath == keyPath; });
    EXPECT_NE(found, rows.end()) << keyPath;
    return found == rows.end() ? ParameterRow{} : *found;
  };
  EXPECT_TRUE(row("simulation.integrator.min_step_s").isDefault);
  EXPECT_FALSE(row("simulation.integrator.max_step_s").isDefault);
  EXPECT_EQ(row("simulation.integrator.max_step_s").origin, "--set simulation.integrator.max_step_s=0.25");
  EXPECT_FALSE(row("simulation.integrator.method").isDefault);
  EXPECT_EQ(row("line.clumps").value, "[]");
  EXPECT_TRUE(row("line.clumps").isDefault);
}

}  // namespace
}  // namespace buoysim::app
