#include "atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace buoysim {

namespace {

// Messages name the file the user asked for; the temporary name only says where the bytes were.
std::runtime_error writeError(const std::filesystem::path& target, const std::filesystem::path& temporary, int error) {
  return std::runtime_error(fmt::format("cannot write '{}': {} (while writing its temporary file '{}')",
                                        target.string(), std::strerror(error), temporary.string()));
}

// The rename itself must reach the disk for the new name to survive a power cut.
void syncDirectoryOf(const std::filesystem::path& target) {
  const std::filesystem::path directory = target.has_parent_path() ? target.parent_path() : ".";
  const int descriptor = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (descriptor < 0) return;  // the file is complete and renamed; only durability is lost
  ::fsync(descriptor);
  ::close(descriptor);
}

// Renames the complete (synced) temporary file over target and makes the rename durable
// (unless the caller syncs later: AtomicFile::commitUnsynced).
void renameIntoPlace(const std::filesystem::path& temporary, const std::filesystem::path& target,
                     bool syncDirectory = true) {
  std::error_code error;
  std::filesystem::rename(temporary, target, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error(fmt::format("cannot write '{}': renaming its temporary file '{}' failed: {}",
                                         target.string(), temporary.string(), error.message()));
  }
  if (syncDirectory) syncDirectoryOf(target);
}

}  // namespace

// Unique per process and writer: two writers of one target in one process (threads of a
// sweep) never share a temporary file.
std::filesystem::path temporaryNameFor(const std::filesystem::path& target) {
  static std::atomic<unsigned long> writers{0};
  std::filesystem::path temporary = target;
  temporary += fmt::format(".tmp-{}-{}", static_cast<long>(::getpid()), writers.fetch_add(1));
  return temporary;
}

void commitTemporaryFile(const std::filesystem::path& temporary, const std::filesystem::path& target) {
  const int descriptor = ::open(temporary.c_str(), O_WRONLY | O_CLOEXEC);
  const int syncError = descriptor < 0 ? errno : (::fsync(descriptor) == 0 ? 0 : errno);
  if (descriptor >= 0) ::close(descriptor);
  if (syncError != 0) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw writeError(target, temporary, syncError);
  }
  renameIntoPlace(temporary, target);
}

AtomicFile::AtomicFile(std::filesystem::path target)
    : target_(std::move(target)), temporary_(temporaryNameFor(target_)) {
  file_ = std::fopen(temporary_.c_str(), "wbx");  // x: never reuse an existing file
  if (file_ == nullptr) throw writeError(target_, temporary_, errno);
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
  if (file_ == nullptr) throw std::logic_error(fmt::format("'{}' was written after commit()", target_.string()));
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) throw writeError(target_, temporary_, errno);
}

void AtomicFile::flush() {
  if (file_ == nullptr) return;
  if (std::fflush(file_) != 0) throw writeError(target_, temporary_, errno);
}

void AtomicFile::commit() { closeAndRename(true); }

void AtomicFile::commitUnsynced() { closeAndRename(false); }

void AtomicFile::closeAndRename(bool sync) {
  if (file_ == nullptr) throw std::logic_error(fmt::format("'{}' was committed twice", target_.string()));
  flush();
  // A full disk may only show here, when the file system allocates the blocks.
  if (sync && ::fsync(::fileno(file_)) != 0) throw writeError(target_, temporary_, errno);
  const int closed = std::fclose(file_);
  file_ = nullptr;
  std::error_code error;
  if (closed != 0) {
    const int closeError = errno;
    std::filesystem::remove(temporary_, error);
    throw writeError(target_, temporary_, closeError);
  }
  renameIntoPlace(temporary_, target_, sync);
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view text) {
  AtomicFile file(path);
  file.write(text);
  file.commit();
}

void writeFileAtomicallyUnsynced(const std::filesystem::path& path, std::string_view text) {
  AtomicFile file(path);
  file.write(text);
  file.commitUnsynced();
}

void syncFileSystemOf(const std::filesystem::path& directory) {
  const int descriptor = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  const int error = descriptor < 0 ? errno : (::syncfs(descriptor) == 0 ? 0 : errno);
  if (descriptor >= 0) ::close(descriptor);
  if (error != 0)
    throw std::runtime_error(fmt::format("cannot write the files in '{}': syncing them failed: {}", directory.string(),
                                         std::strerror(error)));
}

void ensureDirectory(const std::filesystem::path& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error || !std::filesystem::is_directory(directory))
    throw std::runtime_error(fmt::format("cannot create the output folder '{}': {}", directory.string(),
                                         error ? error.message() : "a file of that name is in the way"));
}

}  // namespace buoysim
