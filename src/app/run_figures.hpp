// The figures of one run, from its RunAnalysis: the mean profile with the envelope swept
// over the last wave period, the profile coloured by mean tension, the top and anchor
// tension traces with the analysis window, and the range graph along the rope.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/run_analysis.hpp"
#include "core/model.hpp"
#include "plot/profile_figure.hpp"
#include "scene/scene_def.hpp"

namespace buoysim::app {

// The conditions of a run for titles: "H = 1 m, T = 10 s, U = 0.30 m/s, 40 elements".
std::string runConditions(const SceneDef& scene);

// The run's mean profile as one series of a profile figure, with its envelope if asked.
ProfileSeries meanProfileSeries(std::string label, const Model& model, const RunAnalysis& analysis,
                                bool withEnvelope);

// Writes profile, tension_profile, tension_timeseries and tension_range (.png, .svg, .csv)
// into directory; returns the images written.
std::vector<std::filesystem::path> writeRunFigures(const SceneDef& scene, const Model& model,
                                                   const RunAnalysis& analysis,
                                                   const std::filesystem::path& directory);

}  // namespace buoysim::app
