#include "analysis/sinker_track.hpp"

#include <cmath>
#include <stdexcept>

namespace buoysim {

SinkerTrack::SinkerTrack(TimeWindow window) : window_(window) {}

void SinkerTrack::add(const Frame& frame) {
  const std::size_t nodes = frame.nodeX_m.size();
  if (nodes == 0 || frame.nodeY_m.size() != nodes || frame.nodeZ_m.size() != nodes)
    throw std::invalid_argument("sinker track: a frame needs one X, Y and Z per node");
  time_s_.push_back(frame.time_s);
  x_m_.push_back(frame.nodeX_m.back());
  y_m_.push_back(frame.nodeY_m.back());
  lastPosition_m_ = {frame.nodeX_m.back(), frame.nodeY_m.back(), frame.nodeZ_m.back()};
  lastDragDistance_m_ = frame.sinkerDragDistance_m;
  if (!window_.contains(frame.time_s)) return;
  if (windowSamples_ == 0) windowFirstDragDistance_m_ = frame.sinkerDragDistance_m;
  windowLastDragDistance_m_ = frame.sinkerDragDistance_m;
  ++windowSamples_;
  if (frame.sinkerBedForce_N == 0.0) ++windowLifted_;  // the contact's N is exactly 0 off the bed
}

SinkerMotion SinkerTrack::motion(double staticX_m, double staticY_m) const {
  SinkerMotion motion;
  motion.frames = static_cast<long>(time_s_.size());
  motion.dragDistance_m = lastDragDistance_m_;
  motion.finalPosition_m = lastPosition_m_;
  for (std::size_t i = 0; i < time_s_.size(); ++i) {
    const double displacement_m = std::hypot(x_m_[i] - staticX_m, y_m_[i] - staticY_m);
    if (displacement_m > motion.maxDisplacement_m) {
      motion.maxDisplacement_m = displacement_m;
      motion.maxDisplacementTime_s = time_s_[i];
    }
  }
  motion.windowSamples = windowSamples_;
  if (windowSamples_ > 0) {
    motion.windowDragDistance_m = windowLastDragDistance_m_ - windowFirstDragDistance_m_;
    motion.liftedFraction =
        static_cast<double>(windowLifted_) / static_cast<double>(windowSamples_);
  }
  return motion;
}

}  // namespace buoysim
