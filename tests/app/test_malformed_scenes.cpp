// The malformed-scene corpus (tests/scene/malformed/, described by its MANIFEST): each file
// goes through the real binary, `check` and `simulate`, and must be refused with exit code
// 2, its message at its line and column on stderr, and nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "process_runner.hpp"

namespace buoysim::app {
namespace {

namespace fs = std::filesystem;

struct MalformedScene {
  std::string file;
  std::string where;     // "line:col", or "-" for the file as a whole
  std::string fragment;  // part of the message after "error: "
};

// gtest prints a parameter in a test's name and failures; the file says which case it is.
void PrintTo(const MalformedScene& scene, std::ostream* out) { *out << scene.file; }

std::string trimmed(const std::string& text) {
  const std::size_t first = text.find_first_not_of(' ');
  const std::size_t last = text.find_last_not_of(' ');
  return first == std::string::npos ? "" : text.substr(first, last - first + 1);
}

std::vector<MalformedScene> readManifest() {
  std::vector<MalformedScene> scenes;
  std::ifstream manifest(fs::path(BUOYSIM_MALFORMED_DIR) / "MANIFEST");
  for (std::string line; std::getline(manifest, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t bar1 = line.find('|'), bar2 = line.find('|', bar1 + 1);
    if (bar2 == std::string::npos) continue;  // reported by ManifestCoversTheCorpus
    scenes.push_back({trimmed(line.substr(0, bar1)), trimmed(line.substr(bar1 + 1, bar2 - bar1 - 1)),
                      trimmed(line.substr(bar2 + 1))});
  }
  return scenes;
}

std::string testName(const ::testing::TestParamInfo<MalformedScene>& info) {
  std::string name = info.param.file.substr(0, info.param.file.find('.'));
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

class MalformedSceneFile : public ::testing::TestWithParam<MalformedScene> {};

TEST_P(MalformedSceneFile, IsRefusedWithItsMessageAndPositionAndNothingWritten) {
  const MalformedScene& scene = GetParam();
  const std::string path = (fs::path(BUOYSIM_MALFORMED_DIR) / scene.file).string();
  const std::string expected =
      path + (scene.where == "-" ? "" : ":" + scene.where) + ": error: " + scene.fragment;
  const fs::path out = test::freshTestDirectory() / "out";
  for (const char* command : {"check", "simulate"}) {
    std::vector<std::string> arguments{test::buoysimExecutable(), command, path};
    if (std::string(command) == "simulate") arguments.insert(arguments.end(), {"-o", out.string()});
    const test::ProcessResult result = test::runProcess(arguments);
    EXPECT_EQ(result.exitCode, 2) << command << "\n" << result.err;
    EXPECT_EQ(result.err.rfind(path, 0), 0u) << command << ": stderr does not start with the file's name\n"
                                             << result.err;
    EXPECT_NE(result.err.find(expected), std::string::npos) << command << ": expected\n  " << expected
                                                            << "\nin\n  " << result.err;
    EXPECT_EQ(result.out, "") << command;
  }
  EXPECT_FALSE(fs::exists(out)) << "a refused scene created its output folder";
}

INSTANTIATE_TEST_SUITE_P(Corpus, MalformedSceneFile, ::testing::ValuesIn(readManifest()), testName);

TEST(MalformedSceneCorpus, ManifestCoversTheCorpus) {
  const std::vector<MalformedScene> scenes = readManifest();
  EXPECT_GE(scenes.size(), 30u);
  std::set<std::string> listed;
  for (const MalformedScene& scene : scenes) {
    EXPECT_TRUE(listed.insert(scene.file).second) << scene.file << " is listed twice";
    EXPECT_FALSE(scene.fragment.empty()) << scene.file;
  }
  for (const auto& entry : fs::directory_iterator(BUOYSIM_MALFORMED_DIR)) {
    const std::string name = entry.path().filename().string();
    if (name != "MANIFEST") {
      EXPECT_TRUE(listed.count(name)) << name << " is not in the MANIFEST";
    }
  }
  for (const std::string& name : listed) EXPECT_TRUE(fs::exists(fs::path(BUOYSIM_MALFORMED_DIR) / name)) << name;
}

}  // namespace
}  // namespace buoysim::app
