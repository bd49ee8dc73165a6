// What the figures of one run need, accumulated frame by frame (a FrameSink): tension
// statistics per element over the analysis window (the range graph), the time-averaged
// node positions (the mean profile), the envelope of the profiles over the last wave
// period of the window, and the top and anchor tension traces of the whole run.
#pragma once

#include <cstddef>
#include <vector>

#include "core/frame.hpp"
#include "core/model_def.hpp"
#include "core/statistics.hpp"
#include "plot/profile_envelope.hpp"

namespace buoysim {

struct AnalysisWindow {
  double start_s = 100.0;          // statistics and mean profile over [start_s, end_s]
  double end_s = 600.0;
  double envelopeStart_s = 590.0;  // the envelope over [envelopeStart_s, end_s]
};

// The project's window (analysis_start_s to the end of the run) with the envelope over
// the last wave period, or over the whole window without waves or when the window is
// shorter than a period.
AnalysisWindow analysisWindowFor(const SimulationDef& simulation, const WaveDef& waves);

class RunAnalysis {
 public:
  explicit RunAnalysis(AnalysisWindow window);

  // FrameSink-compatible: accumulates the frame and asks for more.
  bool operator()(const Frame& frame);
  void add(const Frame& frame);

  const AnalysisWindow& window() const { return window_; }
  std::size_t windowSampleCount() const { return windowSamples_; }

  // Whole run, one entry per frame.
  const std::vector<double>& time_s() const { return time_s_; }
  const std::vector<double>& topTension_N() const { return topTension_N_; }
  const std::vector<double>& anchorTension_N() const { return anchorTension_N_; }

  // Over the window; element e joins node e and e + 1.
  const std::vector<RunningStatistics>& elementTension() const { return elementTension_; }
  std::vector<double> elementMinTension_N() const;
  std::vector<double> elementMeanTension_N() const;
  std::vector<double> elementMaxTension_N() const;
  const RunningStatistics& topTension() const { return topStatistics_; }
  const RunningStatistics& anchorTension() const { return anchorStatistics_; }

  // Time-averaged node positions (node 0 = buoy, Z down); empty before the window.
  std::vector<double> meanNodeX_m() const;
  std::vector<double> meanNodeZ_m() const;
  const ProfileEnvelope& envelope() const { return envelope_; }

 private:
  AnalysisWindow window_;
  std::vector<double> time_s_;
  std::vector<double> topTension_N_;
  std::vector<double> anchorTension_N_;
  std::vector<RunningStatistics> elementTension_;
  RunningStatistics topStatistics_;
  RunningStatistics anchorStatistics_;
  std::vector<double> sumNodeX_m_;
  std::vector<double> sumNodeZ_m_;
  std::size_t windowSamples_ = 0;
  ProfileEnvelope envelope_;
};

}  // namespace buoysim
