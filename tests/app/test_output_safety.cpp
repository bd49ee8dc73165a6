// Outputs are safe: a run never overwrites another's outputs without --force, and a folder
// that cannot be written or a full disk is a clear error (exit 1) that names the path and
// leaves no half-written file under a final name.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "study/output_folder.hpp"
#include "process_runner.hpp"

namespace buoysim::study {
namespace {

namespace fs = std::filesystem;
using test::buoysimExecutable;
using test::readFile;
using test::runProcess;

// A short dynamic run of the paper's scene into outputDir, with extra arguments.
std::vector<std::string> simulateInto(const fs::path& outputDir, std::vector<std::string> extra = {}) {
  return test::simulatePaperInto(outputDir, 2.0, extra);
}

std::vector<std::string> entriesOf(const fs::path& directory) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(directory)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

const std::vector<std::string> kSimulateOutputs{"nodes.csv", "summary.json", "timeseries.csv"};

TEST(OutputFolder, SecondRunIntoTheSameFolderIsRefusedWithoutForce) {
  const fs::path out = test::freshTestDirectory() / "run";
  const auto first = runProcess(simulateInto(out));
  ASSERT_EQ(first.exitCode, 0) << first.err;
  const std::string summary = readFile(out / "summary.json");

  const auto second = runProcess(simulateInto(out, {"--set", "waves.height_m=2"}));
  EXPECT_EQ(second.exitCode, 2);
  EXPECT_NE(second.err.find("buoysim: error: the output folder '" + out.string() +
                            "' already holds the outputs of a run (nodes.csv, summary.json, timeseries.csv); "
                            "give --force to replace them"),
            std::string::npos)
      << second.err;
  EXPECT_EQ(readFile(out / "summary.json"), summary) << "the refused run touched the first run's summary";

  const auto forced = runProcess(simulateInto(out, {"--set", "waves.height_m=2", "--force"}));
  ASSERT_EQ(forced.exitCode, 0) << forced.err;
  EXPECT_NE(readFile(out / "summary.json"), summary);
  EXPECT_EQ(entriesOf(out), kSimulateOutputs);  // replaced in place, no temporary files left
}

TEST(OutputFolder, StaticsRefusesAFolderWithOutputsToo) {
  const fs::path out = test::freshTestDirectory() / "statics";
  const std::vector<std::string> statics{buoysimExecutable(), "statics", "scenes/paper.yaml", "-o", out.string()};
  ASSERT_EQ(runProcess(statics).exitCode, 0);
  const auto again = runProcess(statics);
  EXPECT_EQ(again.exitCode, 2);
  EXPECT_NE(again.err.find("(statics.json, statics_profile.csv); give --force"), std::string::npos) << again.err;
  std::vector<std::string> forced = statics;
  forced.push_back("--force");
  EXPECT_EQ(runProcess(forced).exitCode, 0);
}

TEST(OutputFolder, KnowsWhatBuoysimWrites) {
  const fs::path dir = test::freshTestDirectory();
  std::ofstream(dir / "notes.txt") << "mine\n";
  std::ofstream(dir / "timeseries.csv.tmp-123-0") << "left by a killed run\n";
  EXPECT_TRUE(existingOutputs(dir).empty()) << "a user's file or a dead run's temporary file is not an output";
  EXPECT_NO_THROW(claimOutputDir(dir, false));
  fs::create_directory(dir / "frames");
  std::ofstream(dir / "paper.mp4") << "";
  EXPECT_EQ(existingOutputs(dir), (std::vector<fs::path>{"frames", "paper.mp4"}));
  const std::string_view table[] = {"notes.txt"};
  EXPECT_EQ(existingOutputs(dir, table).size(), 3u);
  EXPECT_THROW(claimOutputDir(dir, false), std::runtime_error);
  EXPECT_NO_THROW(claimOutputDir(dir, true));
  EXPECT_NO_THROW(claimOutputDir(dir / "new" / "nested", false));
  EXPECT_TRUE(fs::is_directory(dir / "new" / "nested"));
}

// As root, permissions do not stop a write: the run then drops to 'nobody'.
TEST(OutputFolder, UnwritableFolderIsARuntimeFailureNamingIt) {
  const fs::path out = test::freshTestDirectory() / "read_only";
  fs::create_directories(out);
  fs::permissions(out, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read | fs::perms::group_exec |
                           fs::perms::others_read | fs::perms::others_exec);
  test::ProcessOptions options;
  options.unprivileged = true;
  const auto result = runProcess(simulateInto(out), options);
  EXPECT_EQ(result.exitCode, 1) << result.err;
  EXPECT_NE(result.err.find("buoysim: error: cannot write into the output folder '" + out.string() +
                            "': Permission denied"),
            std::string::npos)
      << result.err;
  EXPECT_TRUE(fs::is_empty(out));
}

TEST(OutputFolder, FolderPathThroughAFileIsARuntimeFailureNamingIt) {
  const fs::path file = test::freshTestDirectory() / "a_file";
  std::ofstream(file) << "not a folder\n";
  const auto result = runProcess(simulateInto(file / "run"));
  EXPECT_EQ(result.exitCode, 1);
  EXPECT_NE(result.err.find("buoysim: error: cannot create the output folder '" + (file / "run").string() + "'"),
            std::string::npos)
      << result.err;
}

// RLIMIT_FSIZE fails writes with EFBIG as a full disk fails them with ENOSPC.
TEST(OutputFolder, FullDiskIsARuntimeFailureAndLeavesNoFileUnderAFinalName) {
  const fs::path out = test::freshTestDirectory() / "full";
  test::ProcessOptions options;
  options.fileSizeLimit_bytes = 6000;  // the CSV headers fit, the first few seconds of nodes.csv do not
  const auto result = runProcess(simulateInto(out), options);
  EXPECT_EQ(result.exitCode, 1) << result.err;
  EXPECT_NE(result.err.find("buoysim: error: cannot write '" + (out / "nodes.csv").string() + "': File too large"),
            std::string::npos)
      << result.err;
  EXPECT_TRUE(fs::is_empty(out)) << "left: " << testing::PrintToString(entriesOf(out));
}

}  // namespace
}  // namespace buoysim::study
