// Runs the real buoysim binary (or any program) as a child process and collects what it
// said and how it ended, for tests of exit codes, messages and files on disk. The child's
// output goes to files, not pipes, so a chatty child can never block; waiting is waitpid,
// never a sleep.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace buoysim::test {

struct ProcessOptions {
  std::vector<std::string> environment;          // extra "NAME=value" entries
  std::optional<long> fileSizeLimit_bytes;       // RLIMIT_FSIZE: writes past it fail with EFBIG, like a full disk
  bool unprivileged = false;                     // as root, run as 'nobody' so that file permissions apply
  std::optional<std::filesystem::path> stdoutTo; // e.g. /dev/full; otherwise captured
};

struct ProcessResult {
  int exitCode = -1;   // when it exited
  int signal = 0;      // when a signal ended it
  std::string out;     // standard output (empty when redirected)
  std::string err;     // standard error
  long peakRss_kB = 0; // the child's largest resident set (wait4's ru_maxrss), this child alone
};

ProcessResult runProcess(const std::vector<std::string>& arguments, const ProcessOptions& options = {});

// The buoysim binary of this build.
std::string buoysimExecutable();

// `buoysim simulate scenes/paper.yaml -o outputDir --duration duration_s` with the analysis
// window from 0, followed by the extra arguments.
std::vector<std::string> simulatePaperInto(const std::filesystem::path& outputDir, double duration_s,
                                           const std::vector<std::string>& extraArguments = {});

// A fresh, empty directory under the system temp folder, named after the running test.
std::filesystem::path freshTestDirectory(const std::string& tag = "");

std::string readFile(const std::filesystem::path& path);

}  // namespace buoysim::test
