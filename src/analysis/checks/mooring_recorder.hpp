// Fills a run's MooringRecord (analysis/checks/mooring_record.hpp) from its frames within the
// analysis window: the quantities the design checks need that summary.json does not keep
// (every element's tension series; the line's pull on the anchor along its last element,
// horizontal and upward; the line grounded next to the anchor; the buoy's track, freeboard and
// tilt). Nothing of it goes into the run's existing outputs.
#pragma once

#include <vector>

#include "analysis/checks/mooring_record.hpp"
#include "analysis/time_window.hpp"
#include "core/frame.hpp"
#include "core/model/model.hpp"

namespace buoysim {

class MooringRecorder {
 public:
  // Keeps what it needs of the model (the recorder may outlive it); sampleInterval_s is the
  // run's output step.
  MooringRecorder(const Model& model, TimeWindow window, double sampleInterval_s);

  // Every frame of the run, in time order; those outside the window are skipped. Throws
  // std::invalid_argument for a frame of another node or element count than the model's.
  void add(const Frame& frame);

  const MooringRecord& record() const { return record_; }
  MooringRecord take() { return std::move(record_); }

 private:
  std::vector<double> restLength_m_;  // of each element
  double depth_m_ = 0.0;               // the seabed's Z
  double buoyHeight_m_ = 0.0;          // H_b of the point buoy
  bool buoyTop_ = true;                // a free buoy, not a prescribed top
  TimeWindow window_;
  MooringRecord record_;
};

}  // namespace buoysim
