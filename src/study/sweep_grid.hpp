// The full grid of a sweep, written once for sweep files (study/sweep_file.hpp) and for
// Python's grid over a loaded scene (buoysim.sweep(scene, vary=...)): the first axis varies
// slowest, index = i0 * n1 + i1 for two axes; run ids "run_000", scene names
// "<sweep>_<run id>".
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "scene/scene_def.hpp"
#include "study/sweep_file.hpp"

namespace buoysim::study {

// The scene of one grid point: positions[a] indexes axes[a].values; the scene returned
// must carry runName (a caller that validates the scene does so with the name set).
using GridPointScene =
    std::function<SceneDef(const std::vector<std::size_t>& positions, const std::string& runName)>;

// Every run of the grid, in index order, each with its values and sceneAt's scene.
std::vector<SweepRun> sweepGrid(const std::string& sweepName, const std::vector<SweepAxis>& axes,
                                const GridPointScene& sceneAt);

// A grid over key paths of a scene file loaded with its overrides: each run the scene
// loaded with the overrides, then `set`, then the run's values (as --set key=value).
// Throws SceneError for a scene the values make invalid.
SweepDef sweepOverScene(const std::string& scenePath, const std::string& sceneName,
                        const std::vector<std::string>& overrides, std::vector<SweepAxis> axes);

}  // namespace buoysim::study
