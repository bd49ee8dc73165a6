#include "report/report_preview.hpp"

#include <algorithm>
#include <stdexcept>

#include "analysis/run_analysis.hpp"
#include "core/simulation.hpp"
#include "plot/units.hpp"

namespace buoysim {

namespace {
constexpr double kTensionPadding = 0.1;    // of the trace's span, either side
constexpr double kMinTensionSpan_kN = 0.1;  // a nearly constant trace still gets an axis
}  // namespace

ReportPreview::ReportPreview(MooringSite site) : site_(site) {}

void ReportPreview::add(const Frame& frame) {
  if (frame.nodeX_m.empty()) return;
  if (frame.nodeY_m.size() != frame.nodeX_m.size())
    throw std::invalid_argument("report preview: a frame needs one Y per X");
  nodeX_m_.insert(nodeX_m_.end(), frame.nodeX_m.begin(), frame.nodeX_m.end());
  nodeY_m_.insert(nodeY_m_.end(), frame.nodeY_m.begin(), frame.nodeY_m.end());
  sumBuoyX_m_ += frame.nodeX_m.front();
  sumBuoyY_m_ += frame.nodeY_m.front();
  time_s_.push_back(frame.time_s);
  topTension_N_.push_back(frame.topTension_N());
}

ProfilePlane ReportPreview::plane() const {
  if (time_s_.empty()) return profilePlaneThrough(site_, site_.anchorX_m, site_.anchorY_m);
  const auto frames = static_cast<double>(time_s_.size());
  return profilePlaneThrough(site_, sumBuoyX_m_ / frames, sumBuoyY_m_ / frames);
}

AxisRange ReportPreview::along_m() const {
  if (nodeX_m_.empty()) return {0.0, 0.0};
  const ProfilePlane profilePlane = plane();
  const std::vector<double> along_m = planeCoordinates(profilePlane, nodeX_m_, nodeY_m_).along_m;
  const auto [low, high] = std::minmax_element(along_m.begin(), along_m.end());
  return {*low, *high};
}

AxisRange ReportPreview::tension_kN() const {
  if (topTension_N_.empty()) return {0.0, 1.0};
  const auto [low, high] = std::minmax_element(topTension_N_.begin(), topTension_N_.end());
  const double low_kN = kilonewtonsFromNewtons(*low);
  const double high_kN = kilonewtonsFromNewtons(*high);
  const double middle_kN = 0.5 * (low_kN + high_kN);
  const double halfSpan_kN = std::max(0.5 * (high_kN - low_kN) * (1.0 + 2.0 * kTensionPadding),
                                      0.5 * kMinTensionSpan_kN);
  return {std::max(0.0, middle_kN - halfSpan_kN), middle_kN + halfSpan_kN};
}

ReportPreview previewReport(const Model& model, const SimulationDef& simulation, const State& start,
                            const std::vector<double>& frameTimes_s, const std::function<bool()>& keepGoing) {
  ReportPreview preview(mooringSiteOf(model));
  if (frameTimes_s.empty()) return preview;
  simulateThroughLastOutput(model, simulation, start, frameTimes_s, [&](const Frame& frame) {
    preview.add(frame);
    return !keepGoing || keepGoing();
  });
  return preview;
}

}  // namespace buoysim
