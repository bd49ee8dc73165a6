// The track of a prescribed top (top.motion: table, top.file): a CSV in the project's format
// (data_table_file.hpp) of time and position, optionally velocity, Z positive down:
//   time,x,y,z_down / s,m,m,m    or    time,x,y,z_down,vx,vy,vz_down / s,m,m,m,m/s,m/s,m/s
#pragma once

#include <string>

#include "scene/read_log.hpp"
#include "scene/scene_def.hpp"

namespace buoysim {

// Fills top.table from top.file (nothing unless the top is prescribed by a table).
void readTopTableFile(SceneDef& scene, const std::string& sceneSource, ReadLog& log);

}  // namespace buoysim
