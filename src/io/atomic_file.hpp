// A file that appears under its final name only when complete: written to a temporary
// name in the same directory (<target>.tmp-<pid>-<n>), flushed and synced, then renamed over
// the target, so an older file of that name stays whole until the new one replaces it. If
// the writer is destroyed before commit(), its temporary file is removed; if the process is
// killed, the temporary file stays behind, but no partial file carries the final name.
// Errors (a full disk, a folder that cannot be written) throw std::runtime_error naming
// the target.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace buoysim {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view text);
  void flush();   // push buffered text to the temporary file (outputs so far survive a crash)
  void commit();  // flush, sync, close and rename to the target; throws std::runtime_error on failure
  // The same without the syncs: complete under its final name for every process, durable
  // only after a later syncFileSystemOf (for the many files of one export).
  void commitUnsynced();

  const std::filesystem::path& target() const { return target_; }

 private:
  void closeAndRename(bool sync);

  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::FILE* file_ = nullptr;
};

// For files another library writes by name (FFmpeg's MP4, stb's PNG): write to
// temporaryNameFor(target) — <target>.tmp-<pid>-<n>, unique per process and call — then
// commitTemporaryFile() syncs it, renames it over target and syncs the directory, as
// AtomicFile::commit() does. On failure it removes the temporary file and throws
// std::runtime_error naming the target.
std::filesystem::path temporaryNameFor(const std::filesystem::path& target);
void commitTemporaryFile(const std::filesystem::path& temporary, const std::filesystem::path& target);

// Writes text to path atomically.
void writeFileAtomically(const std::filesystem::path& path, std::string_view text);

// For the many small files of one export (VTK frames, one set per output time): each renamed
// into place complete, without a sync of its own (thousands of syncs took most of a run's
// time); syncFileSystemOf(directory) then makes them durable at once, before the file that
// lists them is committed with writeFileAtomically.
void writeFileAtomicallyUnsynced(const std::filesystem::path& path, std::string_view text);
void syncFileSystemOf(const std::filesystem::path& directory);

// Creates the directory (and parents) or throws with a clear message.
void ensureDirectory(const std::filesystem::path& directory);

}  // namespace buoysim
