// A full disk for one piece of a test: body runs in a child process whose writes past
// limit_bytes fail with EFBIG, as a full disk fails them with ENOSPC (SIGXFSZ ignored), so
// that the limit binds nothing else. The child reports by its exit status.
#pragma once

#include <csignal>
#include <exception>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace buoysim::test {

// How body ended under the limit: "the expected error" when it threw a std::exception whose
// message holds `expected`, "another error", or "no error".
template <class Body>
std::string outcomeUnderFileSizeLimit(long limit_bytes, const std::string& expected, Body body) {
  const pid_t child = ::fork();
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{static_cast<rlim_t>(limit_bytes), RLIM_INFINITY};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    int code = 1;  // no error
    try {
      body();
    } catch (const std::exception& error) {
      code = std::string(error.what()).find(expected) != std::string::npos ? 0 : 2;
    }
    ::_exit(code);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "the expected error";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 1) return "no error";
  return "another error";
}

}  // namespace buoysim::test
