// Atomic outputs: a file appears under its final name only complete. A writer killed before
// commit() leaves nothing under that name (and an older file of that name untouched); a
// full disk or an unwritable folder is an error that names the file.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"

namespace buoysim {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("buoysim_atomic_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  // Runs body in a child process and returns its wait status; the child never returns.
  template <class Body>
  static int inChild(Body body) {
    const pid_t child = ::fork();
    if (child == 0) {
      body();
      ::_exit(0);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    return status;
  }

  fs::path dir_;
};

// Enough rows that stdio has pushed most of them to the temporary file before the kill.
void writeManyRows(CsvWriter& csv) {
  const double row[] = {1.0, 2.0, 3.0};
  for (int i = 0; i < 20000; ++i) csv.writeRow(row);
  csv.flush();
}

TEST_F(AtomicFileTest, WriterThatExitsBeforeCommitLeavesNothingUnderTheFinalName) {
  const fs::path target = dir_ / "timeseries.csv";
  const int status = inChild([&] {
    CsvWriter csv(target, {{"a", "m"}, {"b", "m"}, {"c", "m"}});
    writeManyRows(csv);
    ::_exit(3);  // no destructor, no commit: as if the process died here
  });
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  EXPECT_FALSE(fs::exists(target));
  // What the dead writer left is only its temporary file, never the final name.
  const std::vector<std::string> left = entries();
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0].rfind("timeseries.csv.tmp-", 0), 0u) << left[0];
  EXPECT_GT(fs::file_size(dir_ / left[0]), 100000u);
}

TEST_F(AtomicFileTest, WriterKilledByASignalLeavesTheOlderFileWhole) {
  const fs::path target = dir_ / "summary.json";
  writeFileAtomically(target, "{\"run\": \"the first\"}\n");
  const int status = inChild([&] {
    AtomicFile file(target);
    file.write("{\"run\": \"the second, cut short");
    file.flush();
    std::abort();
  });
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGABRT);
  EXPECT_EQ(read(target), "{\"run\": \"the first\"}\n");
}

TEST_F(AtomicFileTest, CommitReplacesTheFileAndLeavesNoTemporary) {
  const fs::path target = dir_ / "nodes.csv";
  writeFileAtomically(target, "old\n");
  {
    AtomicFile file(target);
    file.write("new\n");
    file.flush();
    EXPECT_EQ(read(target), "old\n");  // until commit, readers see the complete old file
    file.commit();
  }
  EXPECT_EQ(read(target), "new\n");
  EXPECT_EQ(entries(), std::vector<std::string>{"nodes.csv"});
}

TEST_F(AtomicFileTest, AbandonedWriterRemovesItsTemporaryFile) {
  {
    AtomicFile file(dir_ / "statics.json");
    file.write("{}");
  }
  EXPECT_TRUE(entries().empty());
}

TEST_F(AtomicFileTest, MissingFolderIsAnErrorNamingTheFile) {
  const fs::path target = dir_ / "no_such_folder" / "summary.json";
  try {
    AtomicFile file(target);
    FAIL() << "created a file in a missing folder";
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("cannot write '" + target.string() + "'"), std::string::npos) << message;
    EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
  }
}

// A file-size limit makes writes fail with EFBIG exactly as a full disk fails them with
// ENOSPC: the error must surface at write, flush or commit, and the final name stay absent.
TEST_F(AtomicFileTest, FullDiskIsAnErrorAndLeavesNoFileUnderTheFinalName) {
  const fs::path target = dir_ / "timeseries.csv";
  const fs::path report = dir_ / "report.txt";
  const int status = inChild([&] {
    std::signal(SIGXFSZ, SIG_IGN);
    std::string message = "no error";
    {
      const rlimit limit{8192, RLIM_INFINITY};
      ::setrlimit(RLIMIT_FSIZE, &limit);
      try {
        CsvWriter csv(target, {{"a", "m"}, {"b", "m"}, {"c", "m"}});
        writeManyRows(csv);
        csv.commit();
      } catch (const std::runtime_error& error) {
        message = error.what();
      }
    }
    std::ofstream(report) << message;
    ::_exit(0);
  });
  ASSERT_TRUE(WIFEXITED(status));
  const std::string message = read(report);
  EXPECT_NE(message.find("cannot write '" + target.string() + "'"), std::string::npos) << message;
  EXPECT_NE(message.find("File too large"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(entries(), std::vector<std::string>{"report.txt"});  // the temporary file was removed
}

}  // namespace
}  // namespace buoysim
