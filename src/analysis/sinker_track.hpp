// A sinker's motion over a run (issue 25), gathered frame after frame from the frames' last
// node (the sinker) and their drag distance and bed force: how far the bed let it slide, in
// all and within the analysis window, how far it strayed from its static place, where it
// ended, and how often the line lifted it off the bed in the window (summary.json "sinker").
#pragma once

#include <array>
#include <vector>

#include "analysis/time_window.hpp"
#include "core/frame.hpp"

namespace buoysim {

struct SinkerMotion {
  long frames = 0;                   // every frame of the run; the run's values below need one
  double dragDistance_m = 0.0;       // at the last frame: the plastic slip of the whole run
  double maxDisplacement_m = 0.0;    // largest horizontal distance from the static place
  double maxDisplacementTime_s = 0.0;  // the first frame at it
  std::array<double, 3> finalPosition_m{0.0, 0.0, 0.0};  // X, Y, Z down at the last frame
  long windowSamples = 0;            // the window's frames; its values below need one
  double windowDragDistance_m = 0.0;  // the last window frame's drag distance less the first's
  double liftedFraction = 0.0;       // share of the window's frames where the bed's force is 0
};

class SinkerTrack {
 public:
  explicit SinkerTrack(TimeWindow window = {});

  // Every frame of the run, in time order. Throws std::invalid_argument for a frame without
  // one X, Y and Z per node.
  void add(const Frame& frame);

  // Displacements are measured from (staticX_m, staticY_m): the sinker's place in the statics.
  SinkerMotion motion(double staticX_m, double staticY_m) const;

 private:
  TimeWindow window_;
  std::vector<double> time_s_;  // the horizontal track of every frame
  std::vector<double> x_m_;
  std::vector<double> y_m_;
  std::array<double, 3> lastPosition_m_{0.0, 0.0, 0.0};
  double lastDragDistance_m_ = 0.0;
  long windowSamples_ = 0;
  long windowLifted_ = 0;
  double windowFirstDragDistance_m_ = 0.0;
  double windowLastDragDistance_m_ = 0.0;
};

}  // namespace buoysim
