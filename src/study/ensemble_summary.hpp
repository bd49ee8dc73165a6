// The ensemble of a sweep over seeds (MODEL.md "Irregular seas"): when a sweep varies
// waves.seed, its runs at the same values of the other key paths are one ensemble. For each,
// ensemble.json and ensemble.md give the per-seed maxima of the top tension, their Gumbel
// fit by moments, its most probable maximum (the mode) and 90 % value, and the number of seeds.
// Made from sweep.csv's rows, so a merged set of shards gives the same summary.
#pragma once

#include <filesystem>
#include <optional>

#include "plot/csv_table.hpp"

namespace buoysim::study {

inline constexpr const char* kSeedKeyPath = "waves.seed";

// Writes <outputDir>/ensemble.json and ensemble.md if the table has a waves.seed column;
// returns the path of ensemble.json, or nothing for a sweep that does not vary the seed.
std::optional<std::filesystem::path> writeEnsembleSummary(const CsvTable& sweepTable, const std::string& sweepName,
                                                          const std::filesystem::path& outputDir);

}  // namespace buoysim::study
