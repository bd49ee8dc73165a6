// buoysim.Run and buoysim.simulate: a dynamic run recorded by the CLI's own recorder
// (study/recorded_run), its frames kept for arrays, videos, figures and VTK files.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "core/frame.hpp"
#include "python/py_scene.hpp"

namespace buoysim::python {

struct PyRun {
  PyScene scene;        // as run: with the duration and element tensions asked for
  std::vector<Frame> frames;  // every output time
  std::string status;   // completed, interrupted, failed
  std::string failure;
  std::string summaryJson;  // summary.json
  // Contiguous copies of the frames, shared with numpy.
  std::vector<double> time_s, nodes_m, topTension_N, anchorTension_N, elementTension_N, buoyDraft_m,
      surfaceElevation_m;
  std::vector<double> fairleadForce_N;  // a prescribed top's: (n_times, 3), Z down; empty for a buoy
  std::vector<double> sinkerDragDistance_m, sinkerBedForce_N;  // a sinker's; empty for a fixed anchor
};

void bindRun(pybind11::module_& module);

}  // namespace buoysim::python
