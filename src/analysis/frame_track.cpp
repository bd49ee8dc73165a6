#include "analysis/frame_track.hpp"

#include <stdexcept>

namespace buoysim {

FrameTrack::FrameTrack(TimeWindow window, bool keepNodes) : window_(window), keepNodes_(keepNodes) {}

bool FrameTrack::add(const Frame& frame) {
  if (!window_.contains(frame.time_s)) return false;
  const std::size_t nodes = frame.nodeX_m.size();
  if (nodes == 0 || frame.nodeY_m.size() != nodes || frame.nodeZ_m.size() != nodes)
    throw std::invalid_argument("frame track: a frame needs one X, Y and Z per node");
  if (keepNodes_) {
    if (!empty() && nodes != nodeCount_)
      throw std::invalid_argument("frame track: a frame with another number of nodes");
    nodeCount_ = nodes;
    nodeX_m_.insert(nodeX_m_.end(), frame.nodeX_m.begin(), frame.nodeX_m.end());
    nodeY_m_.insert(nodeY_m_.end(), frame.nodeY_m.begin(), frame.nodeY_m.end());
    nodeZ_m_.insert(nodeZ_m_.end(), frame.nodeZ_m.begin(), frame.nodeZ_m.end());
  }
  time_s_.push_back(frame.time_s);
  topTension_N_.push_back(frame.topTension_N());
  anchorTension_N_.push_back(frame.anchorTension_N());
  buoyX_m_.push_back(frame.nodeX_m.front());
  buoyY_m_.push_back(frame.nodeY_m.front());
  buoyZ_m_.push_back(frame.nodeZ_m.front());
  bottomX_m_.push_back(frame.nodeX_m.back());
  bottomY_m_.push_back(frame.nodeY_m.back());
  return true;
}

}  // namespace buoysim
