// The frames of a run that a time window holds, kept frame after frame as plain numbers: the
// time, the top and anchor tensions, the top node's position (the buoy's, or the fairlead's),
// the bottom node's horizontal position (a sinker's track) and, when asked, every node's
// position. The one frame collector behind the run's analysis (its traces, the buoy's track,
// the frames of the envelope) and the video's preview pass (report/report_preview).
#pragma once

#include <cstddef>
#include <vector>

#include "analysis/time_window.hpp"
#include "core/frame.hpp"

namespace buoysim {

class FrameTrack {
 public:
  // keepNodes: every node of every frame too, not only the top node.
  explicit FrameTrack(TimeWindow window = {}, bool keepNodes = false);

  // Keeps the frame when the window holds its time, and says whether it did. Throws
  // std::invalid_argument for a frame without one X, Y and Z per node, or (keepNodes) with
  // another number of nodes than the first.
  bool add(const Frame& frame);

  const TimeWindow& window() const { return window_; }
  std::size_t size() const { return time_s_.size(); }
  bool empty() const { return time_s_.empty(); }

  const std::vector<double>& time_s() const { return time_s_; }
  const std::vector<double>& topTension_N() const { return topTension_N_; }
  const std::vector<double>& anchorTension_N() const { return anchorTension_N_; }
  // Node 0 (X, Y, Z down).
  const std::vector<double>& buoyX_m() const { return buoyX_m_; }
  const std::vector<double>& buoyY_m() const { return buoyY_m_; }
  const std::vector<double>& buoyZ_m() const { return buoyZ_m_; }
  // Node n (X, Y): a sinker's track; a fixed anchor's stays put.
  const std::vector<double>& bottomX_m() const { return bottomX_m_; }
  const std::vector<double>& bottomY_m() const { return bottomY_m_; }
  // With keepNodes: nodeCount() values per frame, frame after frame; empty otherwise.
  std::size_t nodeCount() const { return nodeCount_; }
  const std::vector<double>& nodeX_m() const { return nodeX_m_; }
  const std::vector<double>& nodeY_m() const { return nodeY_m_; }
  const std::vector<double>& nodeZ_m() const { return nodeZ_m_; }

 private:
  TimeWindow window_;
  bool keepNodes_ = false;
  std::size_t nodeCount_ = 0;
  std::vector<double> time_s_;
  std::vector<double> topTension_N_;
  std::vector<double> anchorTension_N_;
  std::vector<double> buoyX_m_;
  std::vector<double> buoyY_m_;
  std::vector<double> buoyZ_m_;
  std::vector<double> bottomX_m_;
  std::vector<double> bottomY_m_;
  std::vector<double> nodeX_m_;
  std::vector<double> nodeY_m_;
  std::vector<double> nodeZ_m_;
};

}  // namespace buoysim
