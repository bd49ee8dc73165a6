#include "report/report_preview.hpp"

#include <algorithm>

#include "core/simulation.hpp"
#include "plot/units.hpp"

namespace buoysim {

namespace {
constexpr double kTensionPadding = 0.1;    // of the trace's span, either side
constexpr double kMinTensionSpan_kN = 0.1;  // a nearly constant trace still gets an axis
}  // namespace

void ReportPreview::add(const Frame& frame) {
  if (frame.nodeX_m.empty()) return;
  const auto [low, high] = std::minmax_element(frame.nodeX_m.begin(), frame.nodeX_m.end());
  if (time_s_.empty()) {
    xMin_m_ = *low;
    xMax_m_ = *high;
  } else {
    xMin_m_ = std::min(xMin_m_, *low);
    xMax_m_ = std::max(xMax_m_, *high);
  }
  time_s_.push_back(frame.time_s);
  topTension_N_.push_back(frame.topTension_N());
}

AxisRange ReportPreview::x_m() const { return {xMin_m_, xMax_m_}; }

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
  ReportPreview preview;
  if (frameTimes_s.empty()) return preview;
  simulateThroughLastOutput(model, simulation, start, frameTimes_s, [&](const Frame& frame) {
    preview.add(frame);
    return !keepGoing || keepGoing();
  });
  return preview;
}

}  // namespace buoysim
