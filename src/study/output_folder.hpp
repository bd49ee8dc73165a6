// An output folder belongs to one run at a time: a command refuses to write into a folder
// that already holds buoysim outputs (another run's, or an earlier run of the same scene)
// unless the user gave --force, so that nothing is overwritten by accident. With --force
// the new outputs replace the old ones file by file, each atomically (io/atomic_file.hpp).
#pragma once

#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

namespace buoysim::study {

// The names buoysim commands write into an output folder: summary.json, timeseries.csv,
// nodes.csv, statics.json, statics_profile.csv, sweep.csv, sweep_shard.json, any *.mp4,
// and the folders frames/, figures/, runs/ and vtk/.
bool isBuoysimOutputName(const std::filesystem::path& name);

// The entries of directory that are buoysim outputs (by isBuoysimOutputName, or named in
// alsoOutputs), sorted; empty if the directory does not exist.
std::vector<std::filesystem::path> existingOutputs(const std::filesystem::path& directory,
                                                   std::span<const std::string_view> alsoOutputs = {});

// Call once per command, before any work, with the folder it will write into:
//  - throws UsageError (exit 2) naming the folder and what it holds if it already holds
//    outputs, unless force;
//  - creates the folder (and its parents) and checks that a file can be created in it,
//    throwing std::runtime_error (exit 1) naming the folder if not.
// alsoOutputs: further file or folder names the command writes (e.g. "table1.md").
void claimOutputDir(const std::filesystem::path& outputDir, bool force,
                    std::span<const std::string_view> alsoOutputs = {});

}  // namespace buoysim::study
