// Key paths from the field tables: validation names a def member and gets the key the scene
// file spells for it, so a key is written once (core/model/model_schema.hpp).
#include <gtest/gtest.h>

#include "core/model/key_paths.hpp"
#include "core/model/model_validation.hpp"

namespace buoysim {
namespace {

ModelDef twoSegmentsWithTable() {
  ModelDef def;
  def.line.segments = {SegmentDef{}, SegmentDef{}};
  def.line.clumps = {ClumpDef{}};
  def.current.profile = CurrentProfileType::Table;
  def.current.table = {CurrentRowDef{0.0, 0.3, 0.0}, CurrentRowDef{30.0, 0.2, 0.0}};
  return def;
}

TEST(KeyPaths, NamesNestedMembersAndListElements) {
  const ModelDef def = twoSegmentsWithTable();
  EXPECT_EQ(keyPathIn(def, fieldRef(def.water.depth_m)), "water.depth_m");
  EXPECT_EQ(keyPathIn(def, fieldRef(def.line.segments[1].length_m)), "line.segments[1].length_m");
  EXPECT_EQ(keyPathIn(def, fieldRef(def.line.clumps[0].at_m)), "line.clumps[0].at_m");
  EXPECT_EQ(keyPathIn(def, fieldRef(def.current.table[1].depth_m)), "current.table[1].depth_m");
  EXPECT_EQ(keyPathIn(def, fieldRef(def.top.z.phase_deg)), "top.z.phase_deg");
  EXPECT_EQ(keyPathIn(def, fieldRef(def.line.segments)), "line.segments");
  // The segment's 'type' stands for its law and chain flag.
  EXPECT_EQ(keyPathIn(def, fieldRef(def.line.segments[0].law)), "line.segments[0].type");
}

TEST(KeyPaths, TellsARecordFromItsFirstMember) {
  const ModelDef def;
  // water and water.depth_m share an address; the type decides.
  EXPECT_EQ(keyPathIn(def, fieldRef(def.water)), "water");
  EXPECT_EQ(keyPathIn(def, fieldRef(def.water.depth_m)), "water.depth_m");
}

TEST(KeyPaths, PrefixesTheRunSection) {
  const SimulationDef simulation;
  EXPECT_EQ(keyPathIn(simulation, fieldRef(simulation.integrator.rtol), "simulation."),
            "simulation.integrator.rtol");
}

TEST(KeyPaths, FindsNothingForAValueOutsideTheDef) {
  const ModelDef def;
  const double copy = def.water.depth_m;
  EXPECT_FALSE(keyPathIn(def, fieldRef(copy)).has_value());
}

TEST(KeyPaths, ValidationIssuesCarryTheKeysAndTheirInputs) {
  ModelDef def = twoSegmentsWithTable();
  def.line.segments[1].diameter_m = -1.0;
  def.current.table[1].depth_m = 500.0;  // below the seabed (60 m)
  const std::vector<DefIssue> issues = validateModelDef(def);
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_EQ(issues[0].keyPath, "current.table[1].depth_m");
  EXPECT_EQ(issues[0].dependsOn, std::vector<std::string>{"water.depth_m"});
  EXPECT_EQ(issues[1].keyPath, "line.segments[1].diameter_m");
  SimulationDef simulation;
  simulation.integrator.min_step_s = 1.0;  // not below max_step_s = 0.5
  const std::vector<DefIssue> runIssues = validateSimulationDef(simulation);
  ASSERT_EQ(runIssues.size(), 1u);
  EXPECT_EQ(runIssues[0].keyPath, "simulation.integrator.min_step_s");
  EXPECT_EQ(runIssues[0].dependsOn, std::vector<std::string>{"simulation.integrator.max_step_s"});
}

}  // namespace
}  // namespace buoysim
