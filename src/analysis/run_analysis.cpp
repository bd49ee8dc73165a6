#include "analysis/run_analysis.hpp"

#include <algorithm>
#include <stdexcept>

namespace buoysim {

namespace {

// Frames sit on an output grid of exact multiples of dt; a tolerance keeps a sample that
// the grid's rounding puts a hair outside the window's ends.
constexpr double kTimeTolerance_s = 1.0e-9;

bool within(double time_s, double start_s, double end_s) {
  return time_s >= start_s - kTimeTolerance_s && time_s <= end_s + kTimeTolerance_s;
}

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
  const bool hasWaves = waves.type != WaveType::None && waves.height_m > 0.0;
  const double lastPeriodStart_s = window.end_s - waves.period_s;
  window.envelopeStart_s = hasWaves && lastPeriodStart_s > window.start_s ? lastPeriodStart_s : window.start_s;
  return window;
}

RunAnalysis::RunAnalysis(AnalysisWindow window) : window_(window) {
  if (!(window.start_s <= window.end_s))
    throw std::invalid_argument("RunAnalysis: the analysis window must start before it ends");
}

bool RunAnalysis::operator()(const Frame& frame) {
  add(frame);
  return true;
}

void RunAnalysis::add(const Frame& frame) {
  time_s_.push_back(frame.time_s);
  topTension_N_.push_back(frame.topTension_N());
  anchorTension_N_.push_back(frame.anchorTension_N());
  if (!within(frame.time_s, window_.start_s, window_.end_s)) return;

  const std::size_t elements = frame.elementTension_N.size();
  const std::size_t nodes = frame.nodeX_m.size();
  if (windowSamples_ == 0) {
    elementTension_.assign(elements, RunningStatistics{});
    sumNodeX_m_.assign(nodes, 0.0);
    sumNodeZ_m_.assign(nodes, 0.0);
  } else if (elements != elementTension_.size() || nodes != sumNodeX_m_.size()) {
    throw std::invalid_argument("RunAnalysis: a frame with another number of nodes or elements");
  }
  for (std::size_t e = 0; e < elements; ++e) elementTension_[e].add(frame.elementTension_N[e]);
  for (std::size_t i = 0; i < nodes; ++i) {
    sumNodeX_m_[i] += frame.nodeX_m[i];
    sumNodeZ_m_[i] += frame.nodeZ_m[i];
  }
  topStatistics_.add(frame.topTension_N());
  anchorStatistics_.add(frame.anchorTension_N());
  ++windowSamples_;
  if (within(frame.time_s, window_.envelopeStart_s, window_.end_s)) envelope_.include(frame.nodeX_m, frame.nodeZ_m);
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

std::vector<double> RunAnalysis::meanNodeX_m() const { return meanOf(sumNodeX_m_, windowSamples_); }
std::vector<double> RunAnalysis::meanNodeZ_m() const { return meanOf(sumNodeZ_m_, windowSamples_); }

}  // namespace buoysim
