// Sweep files: a scene and the values of one or two of its parameters, run as a full grid.
//
//   name: fig7_current
//   scene: paper.yaml                   # relative to the sweep file
//   set: {simulation.duration_s: 600}   # optional, applied to every run
//   vary:
//     current.speed_m_s: [0.5, 1.0, 1.5]
//
// Key paths are those of --set and are checked exactly like it; every problem is reported
// as "file:line:col: error: ..." (SceneError), with did-you-mean for unknown keys.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "scene/scene_def.hpp"

namespace buoysim::study {

struct SweepAxis {
  std::string keyPath;          // e.g. "current.speed_m_s"
  std::vector<double> values;   // in the order written
};

struct SweepRun {
  std::size_t index = 0;        // position in the grid: the first axis varies slowest
  std::string id;               // "run_000": the run's folder under runs/
  std::vector<double> values;   // one per axis
  SceneDef scene;               // the base scene with `set` and this run's values applied
};

struct SweepDef {
  std::string path;             // the sweep file as given
  std::string name;             // output/<name>/ by default
  std::string scenePath;        // resolved against the sweep file's folder
  std::vector<SweepAxis> axes;  // one or two
  std::vector<SweepRun> runs;   // the full grid
};

// Reads and checks the sweep file; sceneOverrides (--set) apply to the scene before the
// file's `set`; a non-empty scenePath replaces the file's `scene` (the same sweep on another
// system, e.g. `figures --paper SCENE`). Throws SceneError listing every problem.
SweepDef loadSweep(const std::string& path, const std::vector<std::string>& sceneOverrides = {},
                   const std::string& scenePath = {});

// The unit of a key path from its suffix ("current.speed_m_s" -> "m/s"), "-" if none.
std::string unitOfKeyPath(const std::string& keyPath);

}  // namespace buoysim::study
