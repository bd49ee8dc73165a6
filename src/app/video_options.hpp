// The video options `render` and `run` share: command-line shortcuts for the scene's
// video: and camera: keys, each a --set override so that it is validated like the file.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace buoysim::app {

// Command-line shortcuts for the scene's video:/camera: keys; each becomes a --set
// override, so it is validated exactly like the file.
struct VideoOptions {
  double start_s = -1.0;
  double duration_s = 0.0;
  double fps = 0.0;
  int width = 0;
  int height = 0;
  int msaa = -1;
  bool png = false;
  bool noMp4 = false;
  bool whole = false;
  std::string camera;
  std::string layout;
  std::string shaderDir;

  std::vector<std::string> overrides() const;
};

// --video-start ... --shader-dir.
void addVideoOptions(CLI::App& command, VideoOptions& options);

}  // namespace buoysim::app
