// The malformed-file corpus (tests/scene/malformed/, described by its MANIFEST; the sweep
// files in its sweeps/ and the fit files in its fits/, each with a MANIFEST of its own):
// each file goes through the real binary, by every command that reads its kind (`check`
// and `simulate` a scene, `sweep` a sweep file, `fit` a fit file), and must be refused with
// exit code 2, its message at its line and column on stderr, and nothing written.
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

// A kind of file: its folder of the corpus and the commands that read it.
struct Corpus {
  std::string folder;                 // under tests/scene/malformed; "" for the scenes
  std::vector<std::string> commands;  // each run as `buoysim COMMAND FILE`, with `-o OUT` unless `check`
};

const Corpus kScenes{"", {"check", "simulate"}};
const Corpus kSweeps{"sweeps", {"sweep"}};
const Corpus kFits{"fits", {"fit"}};

struct MalformedEntry {
  const Corpus* corpus = nullptr;
  std::string file;
  std::string where;     // "line:col", or "-" for the file as a whole
  std::string fragment;  // part of the message after "error: "
};

// gtest prints a parameter in a test's name and failures; the file says which case it is.
void PrintTo(const MalformedEntry& malformed, std::ostream* out) { *out << malformed.file; }

fs::path folderOf(const Corpus& corpus) { return fs::path(BUOYSIM_MALFORMED_DIR) / corpus.folder; }

std::string trimmed(const std::string& text) {
  const std::size_t first = text.find_first_not_of(' ');
  const std::size_t last = text.find_last_not_of(' ');
  return first == std::string::npos ? "" : text.substr(first, last - first + 1);
}

std::vector<MalformedEntry> readManifest(const Corpus& corpus) {
  std::vector<MalformedEntry> files;
  std::ifstream manifest(folderOf(corpus) / "MANIFEST");
  for (std::string line; std::getline(manifest, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t bar1 = line.find('|'), bar2 = line.find('|', bar1 + 1);
    if (bar2 == std::string::npos) continue;  // reported by ManifestCoversTheCorpus
    files.push_back({&corpus, trimmed(line.substr(0, bar1)), trimmed(line.substr(bar1 + 1, bar2 - bar1 - 1)),
                     trimmed(line.substr(bar2 + 1))});
  }
  return files;
}

std::string testName(const ::testing::TestParamInfo<MalformedEntry>& info) {
  std::string name = info.param.file.substr(0, info.param.file.find('.'));
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

class MalformedFile : public ::testing::TestWithParam<MalformedEntry> {};

TEST_P(MalformedFile, IsRefusedWithItsMessageAndPositionAndNothingWritten) {
  const MalformedEntry& malformed = GetParam();
  const std::string path = (folderOf(*malformed.corpus) / malformed.file).string();
  const std::string expected =
      path + (malformed.where == "-" ? "" : ":" + malformed.where) + ": error: " + malformed.fragment;
  const fs::path out = test::freshTestDirectory() / "out";
  for (const std::string& command : malformed.corpus->commands) {
    std::vector<std::string> arguments{test::buoysimExecutable(), command, path};
    if (command != "check") arguments.insert(arguments.end(), {"-o", out.string()});
    const test::ProcessResult result = test::runProcess(arguments);
    EXPECT_EQ(result.exitCode, 2) << command << "\n" << result.err;
    EXPECT_EQ(result.err.rfind(path, 0), 0u) << command << ": stderr does not start with the file's name\n"
                                             << result.err;
    EXPECT_NE(result.err.find(expected), std::string::npos) << command << ": expected\n  " << expected
                                                            << "\nin\n  " << result.err;
    EXPECT_EQ(result.out, "") << command;
  }
  EXPECT_FALSE(fs::exists(out)) << "a refused file created its output folder";
}

INSTANTIATE_TEST_SUITE_P(Corpus, MalformedFile, ::testing::ValuesIn(readManifest(kScenes)), testName);
INSTANTIATE_TEST_SUITE_P(SweepCorpus, MalformedFile, ::testing::ValuesIn(readManifest(kSweeps)), testName);
INSTANTIATE_TEST_SUITE_P(FitCorpus, MalformedFile, ::testing::ValuesIn(readManifest(kFits)), testName);

// Every file of each folder is listed once in its MANIFEST, and every listed file exists.
void expectManifestCoversTheFolder(const Corpus& corpus, std::size_t atLeast) {
  const std::vector<MalformedEntry> files = readManifest(corpus);
  EXPECT_GE(files.size(), atLeast) << corpus.folder;
  std::set<std::string> listed;
  for (const MalformedEntry& malformed : files) {
    EXPECT_TRUE(listed.insert(malformed.file).second) << malformed.file << " is listed twice";
    EXPECT_FALSE(malformed.fragment.empty()) << malformed.file;
  }
  for (const auto& entry : fs::directory_iterator(folderOf(corpus))) {
    const std::string name = entry.path().filename().string();
    if (name != "MANIFEST" && !entry.is_directory()) {
      EXPECT_TRUE(listed.count(name)) << name << " is not in the MANIFEST of " << folderOf(corpus);
    }
  }
  for (const std::string& name : listed) EXPECT_TRUE(fs::exists(folderOf(corpus) / name)) << name;
}

TEST(MalformedFileCorpus, ManifestsCoverTheCorpus) {
  expectManifestCoversTheFolder(kScenes, 30);
  expectManifestCoversTheFolder(kSweeps, 15);
  expectManifestCoversTheFolder(kFits, 15);
}

}  // namespace
}  // namespace buoysim::app
