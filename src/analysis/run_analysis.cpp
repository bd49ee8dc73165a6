#include "analysis/run_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>

namespace buoysim {

namespace {

std::vector<double> meanOf(const std::vector<double>& sums, std::size_t count) {
  std::vector<double> mean(sums.size());
  if (count == 0) return {};
  std::transform(sums.begin(), sums.end(), mean.begin(),
                 [count](double sum) { return sum / static_cast<double>(count); });
  return mean;
}

}  // namespace

AnalysisWindow analysisWindowFor(const SimulationDef& simulation, const WaveDef& waves) {
  AnalysisWindow window;
  window.start_s = simulation.analysis_start_s;
  window.end_s = simulation.duration_s;
  const double lastPeriodStart_s = window.end_s - waves.period_s;
  window.envelopeStart_s = hasWaves(waves) && lastPeriodStart_s > window.start_s ? lastPeriodStart_s : window.start_s;
  return window;
}

MooringSite mooringSiteOf(const Model& model) {
  MooringSite site;
  site.anchorX_m = model.anchor_m.x();
  site.anchorY_m = model.anchor_m.y();
  site.waterDepth_m = model.ocean.depth_m();
  const CurrentProfile& current = model.ocean.current();
  if (current.surfaceSpeed_m_s() > 0.0) site.fallbackDirection_deg = current.surfaceDirection_deg();
  return site;
}

RunAnalysis::RunAnalysis(AnalysisWindow window, MooringSite site)
    : window_(window), site_(site), track_(window.statistics()), envelope_(window.envelope(), true) {
  if (!(window.start_s <= window.end_s))
    throw std::invalid_argument("RunAnalysis: the analysis window must start before it ends");
}

bool RunAnalysis::operator()(const Frame& frame) {
  add(frame);
  return true;
}

void RunAnalysis::add(const Frame& frame) {
  run_.add(frame);
  if (frame.spar) {
    if (!spar_) spar_.emplace(window_.statistics());
    spar_->add(frame);
  }
  if (!window_.statistics().contains(frame.time_s)) return;

  const std::size_t elements = frame.elementTension_N.size();
  const std::size_t nodes = frame.nodeX_m.size();
  if (track_.empty()) {
    elementTension_.assign(elements, RunningStatistics{});
    sumNodeX_m_.assign(nodes, 0.0);
    sumNodeY_m_.assign(nodes, 0.0);
    sumNodeZ_m_.assign(nodes, 0.0);
  } else if (elements != elementTension_.size() || nodes != sumNodeX_m_.size()) {
    throw std::invalid_argument("RunAnalysis: a frame with another number of nodes or elements");
  }
  for (std::size_t e = 0; e < elements; ++e) elementTension_[e].add(frame.elementTension_N[e]);
  for (std::size_t i = 0; i < nodes; ++i) {
    sumNodeX_m_[i] += frame.nodeX_m[i];
    sumNodeY_m_[i] += frame.nodeY_m[i];
    sumNodeZ_m_[i] += frame.nodeZ_m[i];
  }
  topStatistics_.add(frame.topTension_N());
  anchorStatistics_.add(frame.anchorTension_N());
  track_.add(frame);
  envelope_.add(frame);  // when its window, the end of this one, holds the frame
}

std::vector<double> RunAnalysis::elementMinTension_N() const {
  std::vector<double> values;
  for (const RunningStatistics& statistics : elementTension_) values.push_back(statistics.min());
  return values;
}

std::vector<double> RunAnalysis::elementMeanTension_N() const {
  std::vector<double> values;
  for (const RunningStatistics& statistics : elementTension_) values.push_back(statistics.mean());
  return values;
}

std::vector<double> RunAnalysis::elementMaxTension_N() const {
  std::vector<double> values;
  for (const RunningStatistics& statistics : elementTension_) values.push_back(statistics.max());
  return values;
}

std::vector<double> RunAnalysis::meanNodeX_m() const { return meanOf(sumNodeX_m_, track_.size()); }
std::vector<double> RunAnalysis::meanNodeY_m() const { return meanOf(sumNodeY_m_, track_.size()); }
std::vector<double> RunAnalysis::meanNodeZ_m() const { return meanOf(sumNodeZ_m_, track_.size()); }

PlaneProfile RunAnalysis::planeProfile() const {
  PlaneProfile profile;
  const std::vector<double> x = meanNodeX_m();
  const std::vector<double> y = meanNodeY_m();
  profile.plane = x.empty() ? profilePlaneThrough(site_, site_.anchorX_m, site_.anchorY_m)
                            : profilePlaneThrough(site_, x.front(), y.front());
  PlaneCoordinates mean = planeCoordinates(profile.plane, x, y);
  profile.along_m = std::move(mean.along_m);
  profile.offPlane_m = std::move(mean.offPlane_m);
  profile.z_down_m = meanNodeZ_m();
  const auto largestAbs = [](double largest, std::span<const double> values) {
    for (double value : values) largest = std::max(largest, std::abs(value));
    return largest;
  };
  double maxAbsOffPlane_m = largestAbs(0.0, profile.offPlane_m);
  profile.maxAbsOffPlaneMean_m = maxAbsOffPlane_m;

  const std::size_t nodes = sumNodeX_m_.size();
  const std::span<const double> x_m(envelope_.nodeX_m()), y_m(envelope_.nodeY_m()), z_m(envelope_.nodeZ_m());
  for (std::size_t first = 0; nodes > 0 && first < x_m.size(); first += nodes) {
    const PlaneCoordinates frame =
        planeCoordinates(profile.plane, x_m.subspan(first, nodes), y_m.subspan(first, nodes));
    profile.envelope.include(frame.along_m, z_m.subspan(first, nodes));
    profile.planEnvelope.include(frame.along_m, frame.offPlane_m);
    maxAbsOffPlane_m = largestAbs(maxAbsOffPlane_m, frame.offPlane_m);
  }
  profile.maxAbsOffPlane_m = maxAbsOffPlane_m;
  profile.offPlaneThreshold_m = offPlaneThreshold_m(site_.waterDepth_m);
  profile.leavesPlane = leavesPlane(maxAbsOffPlane_m, site_.waterDepth_m);
  return profile;
}

PlanOutline sweptPlanOutline(const PlaneProfile& profile) {
  PlanOutline outline;
  // One metre the same both ways: the plan is drawn on equal axes.
  const EnvelopeOutline band = envelopeOutline(profile.planEnvelope, 1.0);
  for (std::size_t k = 0; k < band.x_m.size(); ++k) {
    outline.x_m.push_back(profile.plane.x_m(band.x_m[k], band.z_down_m[k]));
    outline.y_m.push_back(profile.plane.y_m(band.x_m[k], band.z_down_m[k]));
  }
  return outline;
}

}  // namespace buoysim
