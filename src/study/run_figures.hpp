// The figures of one run, from its RunAnalysis: the mean profile with the envelope swept
// over the last wave period, the profile coloured by mean tension (both in the vertical
// plane through the anchor and the buoy's mean position), the top and anchor tension traces
// with the analysis window, the range graph along the rope, the watch circle, and the plan
// of the mean line when it leaves that plane.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/run_analysis.hpp"
#include "core/model/model.hpp"
#include "plot/profile_figure.hpp"
#include "scene/scene_def.hpp"

namespace buoysim::study {

// The conditions of a run for titles: "H = 1 m, T = 10 s, U = 0.30 m/s, 40 elements", with
// the directions when one is not 0 or the current turns with depth ("H = 1 m, T = 10 s
// towards 0°, U = 0.50 m/s towards 60° (power), 40 elements"). U is the surface speed.
std::string runConditions(const SceneDef& scene);

// The run's mean profile in its plane as one series of a profile figure, with its envelope
// if asked.
ProfileSeries meanProfileSeries(std::string label, const Model& model, const PlaneProfile& profile,
                                bool withEnvelope);

// The analysis a run's figures are drawn from: over the scene's analysis window, about the
// model's mooring site. Fed every frame of the output grid.
RunAnalysis runAnalysisFor(const SceneDef& scene, const Model& model);

// Throws UsageError "no samples in the analysis window (t >= S s): no figures" when the
// analysis holds none (a run shorter than its analysis start).
void requireFigureSamples(const SceneDef& scene, const RunAnalysis& analysis);

// Writes profile, tension_profile, tension_timeseries, tension_range, watch_circle and,
// when the line leaves the profiles' plane, plan (.png, .svg, .csv) into directory, with
// profile_plane.csv (the plane and how far the line strays from it); returns the images.
std::vector<std::filesystem::path> writeRunFigures(const SceneDef& scene, const Model& model,
                                                   const RunAnalysis& analysis,
                                                   const std::filesystem::path& directory);

}  // namespace buoysim::study
