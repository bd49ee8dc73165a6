#include "study/sweep_grid.hpp"

#include <fmt/format.h>

#include "scene/scene_loader.hpp"

namespace buoysim::study {

std::vector<SweepRun> sweepGrid(const std::string& sweepName, const std::vector<SweepAxis>& axes,
                                const GridPointScene& sceneAt) {
  std::size_t runCount = 1;
  for (const SweepAxis& axis : axes) runCount *= axis.values.size();
  std::vector<SweepRun> runs;
  for (std::size_t index = 0; index < runCount; ++index) {
    SweepRun run;
    run.index = index;
    run.id = fmt::format("run_{:03}", index);
    std::vector<std::size_t> positions;
    std::size_t stride = runCount;
    for (const SweepAxis& axis : axes) {
      stride /= axis.values.size();
      positions.push_back((index / stride) % axis.values.size());
      run.values.push_back(axis.values[positions.back()]);
    }
    run.scene = sceneAt(positions, fmt::format("{}_{}", sweepName, run.id));
    runs.push_back(std::move(run));
  }
  return runs;
}

SweepDef sweepOverScene(const std::string& scenePath, const std::string& sceneName,
                        const std::vector<std::string>& overrides, std::vector<SweepAxis> axes) {
  SweepDef sweep;
  sweep.path = scenePath;
  sweep.name = sceneName + "_sweep";
  sweep.scenePath = scenePath;
  sweep.axes = std::move(axes);
  sweep.runs = sweepGrid(sweep.name, sweep.axes, [&](const std::vector<std::size_t>& positions,
                                                     const std::string& runName) {
    std::vector<std::string> runOverrides = overrides;
    for (std::size_t a = 0; a < sweep.axes.size(); ++a)
      runOverrides.push_back(fmt::format("{}={}", sweep.axes[a].keyPath, sweep.axes[a].values[positions[a]]));
    SceneDef scene = loadScene(scenePath, runOverrides);
    scene.name = runName;
    return scene;
  });
  return sweep;
}

}  // namespace buoysim::study
