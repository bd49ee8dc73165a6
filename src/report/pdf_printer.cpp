#include "report/pdf_printer.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "io/atomic_file.hpp"

extern char** environ;

namespace buoysim {
namespace {

bool isExecutableFile(const std::filesystem::path& path) {
  std::error_code error;
  return std::filesystem::is_regular_file(path, error) && ::access(path.c_str(), X_OK) == 0;
}

// A folder of its own for Chromium's profile, removed when the print is done.
class ScratchDirectory {
 public:
  ScratchDirectory() {
    std::string pattern = (std::filesystem::temp_directory_path() / "buoysim-chromium-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error(fmt::format("cannot print to PDF: cannot make a folder for Chromium's profile: {}",
                                           std::strerror(errno)));
    }
    path_ = pattern;
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

std::string lastLines(const std::filesystem::path& log, int count) {
  std::ifstream file(log);
  std::vector<std::string> lines;
  for (std::string line; std::getline(file, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  std::string tail;
  for (std::size_t i = lines.size() > static_cast<std::size_t>(count) ? lines.size() - count : 0; i < lines.size(); ++i) {
    tail += "\n  " + lines[i];
  }
  return tail;
}

bool startsAsPdf(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::array<char, 5> magic{};
  file.read(magic.data(), magic.size());
  return file.gcount() == 5 && std::string_view(magic.data(), magic.size()) == "%PDF-";
}

// Runs argv in a process group of its own, stdout and stderr into log; the exit status, or
// std::nullopt when it did not finish in time (the group is then killed).
std::optional<int> runWithTimeout(const std::vector<std::string>& argv, const std::filesystem::path& log,
                                  double timeout_s) {
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attributes;
  posix_spawn_file_actions_init(&actions);
  posix_spawnattr_init(&attributes);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  std::vector<char*> arguments;
  for (const std::string& argument : argv) arguments.push_back(const_cast<char*>(argument.c_str()));
  arguments.push_back(nullptr);
  pid_t child = 0;
  const int spawned = ::posix_spawn(&child, argv[0].c_str(), &actions, &attributes, arguments.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (spawned != 0) {
    throw std::runtime_error(fmt::format("cannot print to PDF: cannot start '{}': {}", argv[0], std::strerror(spawned)));
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    int status = 0;
    const pid_t done = ::waitpid(child, &status, WNOHANG);
    if (done == child) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (done < 0 && errno != EINTR) {
      throw std::runtime_error(fmt::format("cannot print to PDF: waiting for Chromium failed: {}", std::strerror(errno)));
    }
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(-child, SIGKILL);  // the group Chromium leads: its renderer and GPU processes too
      ::waitpid(child, &status, 0);
      return std::nullopt;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

// file:// URL of an absolute path, its bytes outside RFC 3986's unreserved set and '/'
// percent-encoded (a space, '#', '%' or '?' in a folder name would otherwise cut the URL).
std::string fileUrl(const std::filesystem::path& absolutePath) {
  std::string url = "file://";
  for (const char c : absolutePath.string()) {
    const auto byte = static_cast<unsigned char>(c);
    if (std::isalnum(byte) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/') {
      url += c;
    } else {
      url += fmt::format("%{:02X}", byte);
    }
  }
  return url;
}

}  // namespace

std::optional<std::filesystem::path> findChromium() {
  if (const char* chosen = std::getenv("BUOYSIM_CHROMIUM"); chosen != nullptr && *chosen != '\0') {
    if (isExecutableFile(chosen)) return std::filesystem::path(chosen);
    return std::nullopt;
  }
  const char* path = std::getenv("PATH");
  std::stringstream directories(path != nullptr ? path : "/usr/bin:/bin");
  std::vector<std::filesystem::path> folders;
  for (std::string folder; std::getline(directories, folder, ':');) {
    if (!folder.empty()) folders.emplace_back(folder);
  }
  for (const char* name : {"chromium", "chromium-browser", "google-chrome", "google-chrome-stable"}) {
    for (const std::filesystem::path& folder : folders) {
      if (isExecutableFile(folder / name)) return folder / name;
    }
  }
  return std::nullopt;
}

void printHtmlToPdf(const std::filesystem::path& htmlFile, const std::filesystem::path& pdfFile,
                    const PdfPrintOptions& options) {
  const std::optional<std::filesystem::path> chromium = findChromium();
  if (!chromium) {
    throw std::runtime_error(
        "cannot print to PDF: no Chromium found (install Debian's chromium, scripts/install-deps.sh does; or set "
        "BUOYSIM_CHROMIUM to its executable)");
  }
  std::error_code error;
  const std::filesystem::path page = std::filesystem::absolute(htmlFile, error);
  if (error || !std::filesystem::is_regular_file(page, error)) {
    throw std::runtime_error(fmt::format("cannot print '{}' to PDF: no such file", htmlFile.string()));
  }
  ScratchDirectory profile;
  const std::filesystem::path log = profile.path() / "chromium.log";
  const std::filesystem::path temporary = temporaryNameFor(std::filesystem::absolute(pdfFile));
  std::vector<std::string> argv{chromium->string(),
                                "--headless",
                                "--disable-gpu",
                                "--no-first-run",
                                "--no-default-browser-check",
                                "--disable-extensions",
                                "--user-data-dir=" + profile.path().string(),
                                "--no-pdf-header-footer",
                                "--print-to-pdf=" + temporary.string()};
  if (::geteuid() == 0) argv.push_back("--no-sandbox");
  argv.push_back(fileUrl(page));

  const std::optional<int> status = runWithTimeout(argv, log, options.timeout_s);
  const auto discard = [&] {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
  };
  if (!status) {
    discard();
    throw std::runtime_error(fmt::format("cannot print '{}' to PDF: Chromium did not finish in {} s{}",
                                         htmlFile.string(), options.timeout_s, lastLines(log, 5)));
  }
  if (*status != 0 || !startsAsPdf(temporary)) {
    discard();
    throw std::runtime_error(fmt::format("cannot print '{}' to PDF: Chromium {} and wrote no PDF{}", htmlFile.string(),
                                         *status == 0 ? "exited normally" : fmt::format("exited with status {}", *status),
                                         lastLines(log, 5)));
  }
  commitTemporaryFile(temporary, pdfFile);
}

}  // namespace buoysim
