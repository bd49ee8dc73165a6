// A run as ParaView files (VTK XML, io/vtk_xml_writer), one set per output time:
//   <dir>/line/line_NNNNNN.vtp        the line as a polyline of one line cell per element:
//                                     points = node positions; point
//                                     data position (m), velocity (m/s); cell data (one per
//                                     element) tension (N), strain, utilisation (T/B_s, 0 for
//                                     elements without a breaking strength)
//   <dir>/buoy/buoy_NNNNNN.vtp        the buoy's hull: a vertical cylinder standing on node 0
//                                     (its bottom), its draft as field data
//   <dir>/surface/surface_NNNNNN.vts  the water surface over the system as a structured grid,
//                                     point data elevation (m, up)
//   <dir>/<scene name>.pvd            the collection: every file with its time, the three as
//                                     parts 0, 1, 2 (written last, when the run ends)
// The files use ParaView's Z-up frame, right-handed: x = east (buoysim's Y), y = north
// (buoysim's X), z = up (-z_down); velocities likewise. Each file appears only when complete.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/frame.hpp"
#include "core/model/model.hpp"

namespace buoysim::study {

struct VtkExportSettings {
  int surfacePoints = 33;  // per side of the surface grid
  int every = 1;           // write every n-th frame given
};

class VtkExport {
 public:
  // reference fixes the surface patch: the system's plan extent with a margin.
  VtkExport(const Model& model, std::string name, const Frame& reference, std::filesystem::path directory,
            VtkExportSettings settings = {});

  void add(const Frame& frame);
  // Writes the .pvd of the frames so far and returns its path.
  std::filesystem::path finish();

 private:
  void writeLine(const Frame& frame, const std::filesystem::path& path);
  void writeBuoy(const Frame& frame, const std::filesystem::path& path);
  void writeSurface(const Frame& frame, const std::filesystem::path& path);

  const Model& model_;
  std::string name_;
  std::filesystem::path directory_;
  VtkExportSettings settings_;
  double surfaceX0_m_ = 0.0, surfaceY0_m_ = 0.0, surfaceStep_m_ = 1.0;
  long given_ = 0;
  std::vector<double> times_s_;
  std::vector<double> surfaceElevation_m_;  // one frame's grid (Ocean::elevationGrid_m's order)
};

}  // namespace buoysim::study
