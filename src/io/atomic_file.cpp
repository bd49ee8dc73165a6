#include "atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace buoysim {

namespace {
std::runtime_error ioError(const std::string& action, const std::filesystem::path& path, int error) {
  return std::runtime_error(fmt::format("cannot {} '{}': {}", action, path.string(), std::strerror(error)));
}
}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  temporary_ = target_;
  temporary_ += fmt::format(".tmp-{}", static_cast<long>(::getpid()));
  file_ = std::fopen(temporary_.c_str(), "wb");
  if (file_ == nullptr) throw ioError("create", temporary_, errno);
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) {
    std::fclose(file_);
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
}

void AtomicFile::write(std::string_view text) {
  if (text.empty()) return;
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) throw ioError("write", temporary_, errno);
}

void AtomicFile::flush() {
  if (std::fflush(file_) != 0) throw ioError("write", temporary_, errno);
}

void AtomicFile::commit() {
  flush();
  if (::fsync(::fileno(file_)) != 0) throw ioError("write", temporary_, errno);
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) throw ioError("write", temporary_, errno);
  std::error_code error;
  std::filesystem::rename(temporary_, target_, error);
  if (error) {
    std::filesystem::remove(temporary_, error);
    throw std::runtime_error(fmt::format("cannot rename '{}' to '{}'", temporary_.string(), target_.string()));
  }
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view text) {
  AtomicFile file(path);
  file.write(text);
  file.commit();
}

void ensureDirectory(const std::filesystem::path& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error || !std::filesystem::is_directory(directory))
    throw std::runtime_error(fmt::format("cannot create output directory '{}': {}", directory.string(),
                                         error ? error.message() : "not a directory"));
}

}  // namespace buoysim
