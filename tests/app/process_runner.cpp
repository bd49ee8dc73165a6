#include "process_runner.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <pwd.h>
#include <sstream>
#include <stdexcept>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace buoysim::test {

namespace {

// In the child only: report why it could not start, then leave without running atexit code.
[[noreturn]] void childFailure(const char* what) {
  const std::string message = std::string("process_runner: ") + what + ": " + std::strerror(errno) + "\n";
  if (::write(STDERR_FILENO, message.data(), message.size()) < 0) {}
  ::_exit(127);
}

void redirect(const std::filesystem::path& path, int descriptor, int flags) {
  const int file = ::open(path.c_str(), flags, 0644);
  if (file < 0 || ::dup2(file, descriptor) < 0) childFailure("redirect");
  ::close(file);
}

}  // namespace

ProcessResult runProcess(const std::vector<std::string>& arguments, const ProcessOptions& options) {
  const std::filesystem::path captureDir = freshTestDirectory("capture");
  const std::filesystem::path outPath = captureDir / "stdout", errPath = captureDir / "stderr";
  std::vector<std::string> environment;
  for (char** entry = environ; *entry != nullptr; ++entry) environment.emplace_back(*entry);
  environment.insert(environment.end(), options.environment.begin(), options.environment.end());
  std::vector<char*> argv, envp;
  for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  for (const std::string& entry : environment) envp.push_back(const_cast<char*>(entry.c_str()));
  envp.push_back(nullptr);
  const passwd* nobody = options.unprivileged && ::geteuid() == 0 ? ::getpwnam("nobody") : nullptr;
  if (options.unprivileged && ::geteuid() == 0 && nobody == nullptr) throw std::runtime_error("no user 'nobody'");

  const pid_t child = ::fork();
  if (child < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (child == 0) {
    redirect(options.stdoutTo ? *options.stdoutTo : outPath, STDOUT_FILENO, O_WRONLY | O_CREAT | O_TRUNC);
    redirect(errPath, STDERR_FILENO, O_WRONLY | O_CREAT | O_TRUNC);
    if (options.fileSizeLimit_bytes) {
      // Past the limit the kernel sends SIGXFSZ; ignored, the write fails with EFBIG instead.
      std::signal(SIGXFSZ, SIG_IGN);
      const rlimit limit{static_cast<rlim_t>(*options.fileSizeLimit_bytes),
                         static_cast<rlim_t>(*options.fileSizeLimit_bytes)};
      if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) childFailure("setrlimit");
    }
    if (nobody != nullptr && (::setgid(nobody->pw_gid) != 0 || ::setuid(nobody->pw_uid) != 0))
      childFailure("setuid nobody");
    ::execve(argv[0], argv.data(), envp.data());
    childFailure("execve");
  }
  int status = 0;
  rusage usage{};
  // wait4, not getrusage(RUSAGE_CHILDREN): the latter's ru_maxrss is the largest of all
  // children so far, the former's this child's.
  while (::wait4(child, &status, 0, &usage) < 0)
    if (errno != EINTR) throw std::runtime_error(std::string("wait4: ") + std::strerror(errno));
  ProcessResult result;
  result.peakRss_kB = usage.ru_maxrss;
  if (WIFEXITED(status)) result.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  if (!options.stdoutTo) result.out = readFile(outPath);
  result.err = readFile(errPath);
  std::filesystem::remove_all(captureDir);
  return result;
}

std::string buoysimExecutable() { return BUOYSIM_EXE; }

std::filesystem::path freshTestDirectory(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info == nullptr ? "buoysim" : std::string(info->test_suite_name()) + "_" + info->name();
  if (!tag.empty()) name += "_" + tag;
  for (char& c : name)
    if (c == '/') c = '_';
  const std::filesystem::path directory =
      std::filesystem::temp_directory_path() / ("buoysim_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  return directory;
}

std::vector<std::string> simulatePaperInto(const std::filesystem::path& outputDir, double duration_s,
                                           const std::vector<std::string>& extraArguments) {
  std::vector<std::string> arguments{buoysimExecutable(), "simulate",  "scenes/paper.yaml",
                                     "-o",                outputDir.string(), "--duration",
                                     std::to_string(duration_s), "--set", "simulation.analysis_start_s=0"};
  arguments.insert(arguments.end(), extraArguments.begin(), extraArguments.end());
  return arguments;
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace buoysim::test
