#include "study/output_folder.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "study/usage_error.hpp"
#include "io/atomic_file.hpp"

namespace buoysim::study {

namespace {

constexpr std::array<std::string_view, 11> kOutputNames{
    "summary.json", "timeseries.csv",   "nodes.csv", "statics.json", "statics_profile.csv",
    "sweep.csv",    "sweep_shard.json", "frames",    "figures",      "runs",
    "vtk"};

// A run that cannot write should say so before it spends minutes on the physics.
void checkWritable(const std::filesystem::path& directory) {
  const std::filesystem::path probe = directory / fmt::format(".buoysim-write-test-{}", static_cast<long>(::getpid()));
  const int descriptor = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (descriptor < 0)
    throw std::runtime_error(fmt::format("cannot write into the output folder '{}': {}", directory.string(),
                                         std::strerror(errno)));
  ::close(descriptor);
  ::unlink(probe.c_str());
}

}  // namespace

bool isBuoysimOutputName(const std::filesystem::path& name) {
  const std::string text = name.filename().string();
  return std::find(kOutputNames.begin(), kOutputNames.end(), text) != kOutputNames.end() ||
         name.extension() == ".mp4";
}

std::vector<std::filesystem::path> existingOutputs(const std::filesystem::path& directory,
                                                   std::span<const std::string_view> alsoOutputs) {
  std::vector<std::filesystem::path> found;
  std::error_code error;
  if (!std::filesystem::is_directory(directory, error)) return found;
  for (const auto& entry : std::filesystem::directory_iterator(directory, error)) {
    const std::filesystem::path name = entry.path().filename();
    if (isBuoysimOutputName(name) ||
        std::find(alsoOutputs.begin(), alsoOutputs.end(), name.string()) != alsoOutputs.end())
      found.push_back(name);
  }
  std::sort(found.begin(), found.end());
  return found;
}

void claimOutputDir(const std::filesystem::path& outputDir, bool force,
                    std::span<const std::string_view> alsoOutputs) {
  if (!force) {
    const std::vector<std::filesystem::path> outputs = existingOutputs(outputDir, alsoOutputs);
    if (!outputs.empty()) {
      std::string names;
      for (const std::filesystem::path& name : outputs) names += (names.empty() ? "" : ", ") + name.string();
      throw UsageError(fmt::format("the output folder '{}' already holds the outputs of a run ({}); "
                                   "give --force to replace them, or -o DIR for a fresh folder",
                                   outputDir.string(), names));
    }
  }
  ensureDirectory(outputDir);
  checkWritable(outputDir);
}

}  // namespace buoysim::study
