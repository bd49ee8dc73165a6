// The data file of a 'spectrum' or 'record' sea (waves.file): a CSV in the project's
// format (a header line, a units line, then rows), '#' comment lines and blank lines
// allowed anywhere. Its path is relative to the scene file's folder.
//   spectrum:  frequency,density / Hz,m^2/Hz      record:  time,elevation / s,m
// Problems are logged at the data file's line and column; a file that cannot be opened at
// the scene's waves.file key.
#pragma once

#include <string>

#include "scene/read_log.hpp"
#include "scene/scene_def.hpp"

namespace buoysim {

// Fills waves.spectrum or waves.record from waves.file (nothing for other wave types).
void readWaveTableFile(SceneDef& scene, const std::string& sceneSource, ReadLog& log);

}  // namespace buoysim
