// What a design check reads of one run (issue 23): the run's samples over its analysis window,
// as plain numbers, so that the checks are pure functions of it and a test can write one by
// hand. analysis/checks/mooring_recorder.hpp fills it from a run's frames.
//
// Frame of MODEL.md: X, Y horizontal, Z positive down; the line's elements from the buoy
// (element 0) to the anchor (element n - 1).
#pragma once

#include <vector>

namespace buoysim {

struct MooringRecord {
  double sampleInterval_s = 0.0;  // the output step: samples are equally spaced
  std::vector<double> time_s;     // every sample of the analysis window
  // [element][sample]: the tension of each element.
  std::vector<std::vector<double>> elementTension_N;
  // The line's pull on the anchor (or sinker) at each sample, along its last element: its
  // horizontal magnitude and its vertical component, positive upwards (lifting the anchor).
  std::vector<double> anchorHorizontal_N;
  std::vector<double> anchorUpward_N;
  // The line lying on the seabed next to the anchor: the unstretched length of the elements,
  // counted from the anchor, whose upper node is in seabed contact (penetration > 0).
  std::vector<double> groundedLength_m;
  // The buoy (node 0) and where the anchor lay at the window's start, for the watch circle.
  std::vector<double> buoyX_m;
  std::vector<double> buoyY_m;
  double anchorX_m = 0.0;
  double anchorY_m = 0.0;
  // The buoy's top above the water beside it (the point buoy: H_b - draft; the spar: its deck
  // rim's lowest point, core/frame.hpp); <= 0 is awash. Empty for a prescribed top.
  std::vector<double> freeboard_m;
  // A spar's tilt from the vertical; empty for the point buoy.
  std::vector<double> tilt_deg;
};

}  // namespace buoysim
