#include "report/report_preview.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include "analysis/run_analysis.hpp"
#include "core/simulation.hpp"
#include "plot/units.hpp"

namespace buoysim {

namespace {
constexpr double kTensionPadding = 0.1;    // of the trace's span, either side
constexpr double kMinTensionSpan_kN = 0.1;  // a nearly constant trace still gets an axis
}  // namespace

ReportPreview::ReportPreview(MooringSite site) : site_(site), frames_(TimeWindow{}, true) {}

void ReportPreview::add(const Frame& frame) {
  if (frame.nodeX_m.empty()) return;
  frames_.add(frame);
  for (const double tension_N : frame.elementTension_N) largestTension_N_ = std::max(largestTension_N_, tension_N);
}

ProfilePlane ReportPreview::plane() const {
  if (frames_.empty()) return profilePlaneThrough(site_, site_.anchorX_m, site_.anchorY_m);
  const auto frames = static_cast<double>(frames_.size());
  const auto mean = [frames](const std::vector<double>& values) {
    return std::accumulate(values.begin(), values.end(), 0.0) / frames;
  };
  return profilePlaneThrough(site_, mean(frames_.buoyX_m()), mean(frames_.buoyY_m()));
}

AxisRange ReportPreview::along_m() const {
  if (frames_.empty()) return {0.0, 0.0};
  const ProfilePlane profilePlane = plane();
  const std::vector<double> along_m = planeCoordinates(profilePlane, frames_.nodeX_m(), frames_.nodeY_m()).along_m;
  const auto [low, high] = std::minmax_element(along_m.begin(), along_m.end());
  return {*low, *high};
}

AxisRange ReportPreview::tension_kN() const {
  const std::vector<double>& topTension_N = frames_.topTension_N();
  if (topTension_N.empty()) return {0.0, 1.0};
  const auto [low, high] = std::minmax_element(topTension_N.begin(), topTension_N.end());
  const double low_kN = kilonewtonsFromNewtons(*low);
  const double high_kN = kilonewtonsFromNewtons(*high);
  const double middle_kN = 0.5 * (low_kN + high_kN);
  const double halfSpan_kN = std::max(0.5 * (high_kN - low_kN) * (1.0 + 2.0 * kTensionPadding),
                                      0.5 * kMinTensionSpan_kN);
  return {std::max(0.0, middle_kN - halfSpan_kN), middle_kN + halfSpan_kN};
}

namespace {

constexpr double kPlanPadding = 0.08;  // of the larger span, either side

// values and the anchor's coordinate, widened by pad_m either side.
AxisRange planRange(const std::vector<double>& values, double anchor_m, double pad_m) {
  double low = anchor_m, high = anchor_m;
  for (const double v : values) {
    low = std::min(low, v);
    high = std::max(high, v);
  }
  return {low - pad_m, high + pad_m};
}

}  // namespace

AxisRange ReportPreview::planEast_m() const {
  const std::vector<double>&x_m = frames_.nodeX_m(), &y_m = frames_.nodeY_m();
  const AxisRange east = planRange(y_m, site_.anchorY_m, 0.0), north = planRange(x_m, site_.anchorX_m, 0.0);
  return planRange(y_m, site_.anchorY_m, kPlanPadding * std::max({east.span(), north.span(), 1.0}));
}

AxisRange ReportPreview::planNorth_m() const {
  const std::vector<double>&x_m = frames_.nodeX_m(), &y_m = frames_.nodeY_m();
  const AxisRange east = planRange(y_m, site_.anchorY_m, 0.0), north = planRange(x_m, site_.anchorX_m, 0.0);
  return planRange(x_m, site_.anchorX_m, kPlanPadding * std::max({east.span(), north.span(), 1.0}));
}

std::vector<Vec3> ReportPreview::buoyExtremes_m() const {
  std::vector<Vec3> extremes;
  if (frames_.empty()) return extremes;
  const auto at = [this](std::size_t i) {
    return Vec3(frames_.buoyX_m()[i], frames_.buoyY_m()[i], frames_.buoyZ_m()[i]);
  };
  const auto furthest = [&](const auto& reach) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < frames_.size(); ++i)
      if (reach(at(i)) > reach(at(best))) best = i;
    extremes.push_back(at(best));
  };
  constexpr int kDirections = 8;
  for (int d = 0; d < kDirections; ++d) {
    const double angle_rad = 2.0 * std::numbers::pi * d / kDirections;
    const double cx = std::cos(angle_rad), cy = std::sin(angle_rad);
    furthest([cx, cy](const Vec3& p) { return cx * p.x() + cy * p.y(); });
  }
  furthest([](const Vec3& p) { return p.z(); });
  furthest([](const Vec3& p) { return -p.z(); });
  return extremes;
}

std::optional<WatchCircle> ReportPreview::watchCircle() const {
  // Frame times increase strictly (videoFrameTimes), as computeWatchCircle needs.
  if (frames_.empty()) return std::nullopt;
  return computeWatchCircle(frames_.time_s(), frames_.buoyX_m(), frames_.buoyY_m(), site_.anchorX_m,
                            site_.anchorY_m);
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
