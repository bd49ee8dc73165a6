// `buoysim render --nodes RUN.csv SCENE` and `buoysim render --moordyn INPUT LINE.out`: the
// renderer drawing a run it did not simulate — buoysim's own nodes.csv of an earlier run
// (in its scene), or another simulator's (runs/). The frames at the video's times are the
// recorded ones interpolated; the video, PNG, camera and layout options are render's.
#pragma once

#include <string>
#include <vector>

#include "app/scene_options.hpp"
#include "app/video_options.hpp"

namespace buoysim::app {

struct ExternalRunOptions {
  std::string nodesFile;             // --nodes
  std::vector<std::string> moorDyn;  // --moordyn INPUT LINE.out

  bool given() const { return !nodesFile.empty() || !moorDyn.empty(); }
};

void addExternalRunOptions(CLI::App& command, ExternalRunOptions& options);

int renderExternalRun(const SceneOptions& sceneOptions, const VideoOptions& videoOptions,
                      const ExternalRunOptions& external);

}  // namespace buoysim::app
