// The figures of a run in an irregular sea (plot/sea_figures.hpp), from its RunAnalysis and
// its sea: the elevation at the buoy's mean position over the analysis window against the
// target spectrum, the top tension's spectrum and response, and its peaks' exceedance.
#pragma once

#include <filesystem>
#include <vector>

#include "analysis/run_analysis.hpp"
#include "core/model/model.hpp"
#include "scene/scene_def.hpp"

namespace buoysim::study {

// Writes wave_spectrum, tension_spectrum and exceedance (.png, .svg, .csv) into directory for
// a jonswap, spectrum or record sea; nothing for a regular wave or still water. Returns the images.
std::vector<std::filesystem::path> writeSeaFigures(const SceneDef& scene, const Model& model,
                                                   const RunAnalysis& analysis, const std::filesystem::path& directory,
                                                   const std::string& conditions);

}  // namespace buoysim::study
