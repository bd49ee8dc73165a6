// The one strict YAML file reader (scene/yaml_file.hpp) that scenes, sweep files and fit
// files go through: each refusal with its file, line, column and what was expected, in the
// words of the kind of file. (The malformed-file corpus, tests/scene/malformed/, runs the
// same refusals through the real binary.)
#include <gtest/gtest.h>

#include <string>

#include "scene/yaml_file.hpp"

namespace buoysim {
namespace {

// What parsing text as a file of kind says: SceneError's text, or "parsed".
std::string errorsOf(const std::string& text, const YamlFileKind& kind, const std::string& file = "f.yaml") {
  try {
    parseYamlFile(text, file, kind);
  } catch (const SceneError& error) {
    return error.what();
  }
  return "parsed";
}

TEST(YamlFile, ADuplicateKeyIsRefusedAtItsSecondPlaceWithTheFirst) {
  EXPECT_EQ(errorsOf("name: a\nscene: s.yaml\nname: b\n", kSweepFile),
            "f.yaml:3:1: error: duplicate key 'name' at the top level (first given at 1:1)");
  EXPECT_EQ(errorsOf("name: a\nvary:\n  current.speed_m_s: [1]\n  current.speed_m_s: [2]\n", kSweepFile),
            "f.yaml:4:3: error: duplicate key 'current.speed_m_s' in vary (first given at 3:3)");
}

TEST(YamlFile, DuplicatesAreFoundAtEveryDepthWithTheirKeyPath) {
  const std::string fit =
      "name: a\ncases:\n  - name: calm\n    targets:\n      - {output: top_tension, value: 1}\n"
      "      - {output: top_tension, value: 2, value: 3}\n";
  EXPECT_EQ(errorsOf(fit, kFitFile),
            "f.yaml:6:41: error: duplicate key 'value' in cases[0].targets[1] (first given at 6:31)");
  // In a key's value that the reader never looks into: YAML's rule, not the schema's.
  EXPECT_EQ(errorsOf("name: a\nunknown: {b: [{c: 1, c: 2}]}\n", kSceneFile),
            "f.yaml:2:22: error: duplicate key 'c' in unknown.b[0] (first given at 2:16)");
}

TEST(YamlFile, EveryDuplicateIsReportedInFileOrder) {
  try {
    parseYamlFile("a: 1\nb: {x: 1, x: 2}\na: 3\n", "f.yaml", kSceneFile);
    FAIL() << "parsed";
  } catch (const SceneError& error) {
    ASSERT_EQ(error.diagnostics().size(), 2u);
    EXPECT_EQ(error.diagnostics()[0].format(), "f.yaml:2:11: error: duplicate key 'x' in b (first given at 2:5)");
    EXPECT_EQ(error.diagnostics()[1].format(), "f.yaml:3:1: error: duplicate key 'a' at the top level (first given at 1:1)");
  }
}

TEST(YamlFile, AnAliasedMappingIsCheckedOnceWhereItIsWritten) {
  EXPECT_EQ(errorsOf("base: &b {x: 1, x: 2}\nfirst: *b\nsecond: *b\n", kSceneFile),
            "f.yaml:1:17: error: duplicate key 'x' in base (first given at 1:11)");
  EXPECT_EQ(errorsOf("base: &b {x: 1}\nfirst: *b\nsecond: *b\n", kSceneFile), "parsed");
}

TEST(YamlFile, KeysEqualOnlyInTheirValueAreDistinct) {
  EXPECT_EQ(errorsOf("a: 1\n'a ': 2\nA: 3\n\"b\": 4\n", kSceneFile), "parsed");
  EXPECT_EQ(errorsOf("a: 1\n'a': 2\n", kSceneFile), "f.yaml:2:1: error: duplicate key 'a' at the top level (first given at 1:1)");
}

TEST(YamlFile, BinaryBytesAreNamedInTheKindsWords) {
  EXPECT_EQ(errorsOf("name: a\nscene: b\x01\n", kSweepFile),
            "f.yaml:2:9: error: byte 0x01 is not text: a sweep file is UTF-8 text without control characters");
  EXPECT_EQ(errorsOf("name: \xc3\n", kFitFile),
            "f.yaml:1:7: error: byte 0xc3 is not text: a fit file is UTF-8 text without control characters");
}

TEST(YamlFile, ATabIndentIsNamedAsTheCause) {
  EXPECT_EQ(errorsOf("name: a\nvary:\n\tcurrent.speed_m_s: [1]\n", kSweepFile),
            "f.yaml:3:19: error: invalid YAML: illegal map value (a tab indents this line: YAML indents with spaces "
            "only)");
  EXPECT_EQ(errorsOf("name: a\nscene: s\n\tvary: 1\n", kFitFile),
            "f.yaml:3:1: error: invalid YAML: illegal tab when looking for indentation (a tab indents this line: "
            "YAML indents with spaces only)");
  // A tab that only separates is YAML.
  EXPECT_EQ(errorsOf("name:\ta\n", kSweepFile), "parsed");
}

TEST(YamlFile, DeepNestingIsRefusedAtTheLevelTooMany) {
  std::string deep = "name: a\nb: ";
  for (int i = 0; i < 600; ++i) deep += "[";
  const std::string message = errorsOf(deep, kFitFile);
  EXPECT_EQ(message.rfind("f.yaml:2:", 0), 0u) << message;
  EXPECT_NE(message.find(": error: invalid YAML: nested deeper than 499 levels"), std::string::npos) << message;
}

TEST(YamlFile, OneDocumentHoldingAMapping) {
  EXPECT_EQ(errorsOf("name: a\n---\nname: b\n", kSweepFile),
            "f.yaml: error: the file holds 2 YAML documents; a sweep file is one");
  EXPECT_EQ(errorsOf("name: a\n---\n", kSweepFile), "parsed");  // a trailing marker starts no document
  EXPECT_EQ(errorsOf("# nothing\n", kFitFile),
            "f.yaml: error: the file is empty; a fit file needs at least 'name', 'scene', 'parameters' and 'cases'");
  EXPECT_EQ(errorsOf("", kSweepFile),
            "f.yaml: error: the file is empty; a sweep file needs at least 'name', 'scene' and 'vary'");
  EXPECT_EQ(errorsOf("- name: a\n", kFitFile),
            "f.yaml:1:1: error: expected a mapping of keys ('name', 'scene', 'parameters', 'cases', ...), found a "
            "sequence");
  EXPECT_EQ(errorsOf("words\n", kSweepFile),
            "f.yaml:1:1: error: expected a mapping of keys ('name', 'scene', 'vary', ...), found 'words'");
  EXPECT_EQ(errorsOf(",ame: 1\n", kSweepFile),
            "f.yaml:1:1: error: invalid YAML: no value can be read here (a stray ',', ']' or '}'?)");
}

TEST(YamlFile, AnUnquotedIndexedKeyPathInBracesIsNamedWhereKeysArePaths) {
  const std::string text = "name: a\nset: {line.segments[0].length_m: 85}\n";
  const std::string hint =
      " (a key path with [i] inside {...} must be quoted, e.g. {\"line.segments[0].length_m\": 80}, or written in "
      "block style)";
  EXPECT_EQ(errorsOf(text, kFitFile), "f.yaml:2:20: error: invalid YAML: end of map flow not found" + hint);
  EXPECT_EQ(errorsOf(text, kSweepFile), "f.yaml:2:20: error: invalid YAML: end of map flow not found" + hint);
  EXPECT_EQ(errorsOf(text, kSceneFile), "f.yaml:2:20: error: invalid YAML: end of map flow not found");
  EXPECT_EQ(errorsOf("name: a\nset: {\"line.segments[0].length_m\": 85}\n", kSweepFile), "parsed");
  EXPECT_EQ(errorsOf("name: a\nset: {line.clumps: [], line.segments[0].length_m: 85}\n", kSweepFile),
            "f.yaml:2:37: error: invalid YAML: end of map flow not found" + hint);
  // An unclosed brace without a key path is only that.
  EXPECT_EQ(errorsOf("name: a\nset: {a: 1\nb: 2\n", kFitFile), "f.yaml:3:2: error: invalid YAML: end of map flow not found");
}

TEST(YamlFile, UnreadableFilesInTheKindsWords) {
  const std::string absent = ::testing::TempDir() + "buoysim_absent.fit.yaml";
  try {
    readYamlFile(absent, kFitFile);
    FAIL() << "read";
  } catch (const SceneError& error) {
    EXPECT_EQ(std::string(error.what()), absent + ": error: cannot open the fit file: No such file or directory");
  }
  try {
    readYamlFile(::testing::TempDir(), kSweepFile);
    FAIL() << "read";
  } catch (const SceneError& error) {
    EXPECT_EQ(std::string(error.what()), ::testing::TempDir() + ": error: this is a directory, not a sweep file");
  }
}

}  // namespace
}  // namespace buoysim
