#include "analysis/checks/mooring_recorder.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace buoysim {

MooringRecorder::MooringRecorder(const Model& model, TimeWindow window, double sampleInterval_s)
    : restLength_m_(model.restLength_m),
      depth_m_(model.ocean.depth_m()),
      buoyHeight_m_(model.buoy.height_m),
      buoyTop_(!model.prescribedTop()),
      window_(window) {
  record_.sampleInterval_s = sampleInterval_s;
  record_.elementTension_N.resize(restLength_m_.size());
}

void MooringRecorder::add(const Frame& frame) {
  if (!window_.contains(frame.time_s)) return;
  const int elements = static_cast<int>(restLength_m_.size());
  if (static_cast<int>(frame.elementTension_N.size()) != elements || frame.nodeCount() != elements + 1 ||
      frame.nodeY_m.size() != frame.nodeX_m.size() || frame.nodeZ_m.size() != frame.nodeX_m.size())
    throw std::invalid_argument(fmt::format("mooring record: a frame of {} elements and {} nodes for a line of {} "
                                            "elements",
                                            frame.elementTension_N.size(), frame.nodeCount(), elements));
  const std::size_t anchor = static_cast<std::size_t>(elements);
  if (record_.time_s.empty()) {
    record_.anchorX_m = frame.nodeX_m[anchor];
    record_.anchorY_m = frame.nodeY_m[anchor];
  }
  record_.time_s.push_back(frame.time_s);
  for (int e = 0; e < elements; ++e) record_.elementTension_N[static_cast<std::size_t>(e)].push_back(frame.elementTension_N[e]);

  // The last element's tension pulls the anchor towards node n - 1 (Z down: up is -Z).
  const std::size_t above = anchor - 1;
  const double dx = frame.nodeX_m[above] - frame.nodeX_m[anchor];
  const double dy = frame.nodeY_m[above] - frame.nodeY_m[anchor];
  const double dz = frame.nodeZ_m[above] - frame.nodeZ_m[anchor];
  const double length_m = std::sqrt(dx * dx + dy * dy + dz * dz);
  const double tension_N = frame.anchorTension_N();
  record_.anchorHorizontal_N.push_back(length_m > 0.0 ? tension_N * std::hypot(dx, dy) / length_m : 0.0);
  record_.anchorUpward_N.push_back(length_m > 0.0 ? -tension_N * dz / length_m : 0.0);

  // The seabed's contact rule (core/line/seabed_contact.cpp): a node below the bed, penetration > 0.
  double grounded_m = 0.0;
  for (int e = elements - 1; e >= 0 && frame.nodeZ_m[static_cast<std::size_t>(e)] - depth_m_ > 0.0; --e)
    grounded_m += restLength_m_[static_cast<std::size_t>(e)];
  record_.groundedLength_m.push_back(grounded_m);

  record_.buoyX_m.push_back(frame.nodeX_m.front());
  record_.buoyY_m.push_back(frame.nodeY_m.front());
  if (frame.spar) {
    record_.freeboard_m.push_back(frame.spar->freeboard_m);
    record_.tilt_deg.push_back(frame.spar->tilt_deg);
  } else if (buoyTop_) {
    record_.freeboard_m.push_back(buoyHeight_m_ - frame.buoyDraft_m);  // draft clamped to [0, H_b]
  }
}

}  // namespace buoysim
