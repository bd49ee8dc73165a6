// A spar's attitude over a run (issue 21), gathered frame after frame from Frame::spar: the
// whole run's tilt, heel direction and freeboard (for the figures), and over the analysis window
// the tilt's mean, maximum (with its time and heel direction) and Rayleigh most probable maximum
// for a storm, the least freeboard, the time the deck was awash and the share of the window in
// which the light did not reach the horizon (summary.json "spar").
#pragma once

#include <vector>

#include "analysis/statistics.hpp"
#include "analysis/time_window.hpp"
#include "core/frame.hpp"

namespace buoysim {

struct SparMotion {
  long windowSamples = 0;  // the values below need one
  RunningStatistics tilt_deg;
  double maxTiltTime_s = 0.0;
  double maxTiltHeelDirection_deg = 0.0;
  int tiltUpcrossings = 0;
  double tiltZeroUpcrossingPeriod_s = 0.0;
  double mostProbableMaximumTilt_deg = 0.0;  // mean + sigma sqrt(2 ln(T_storm / T_z))
  double minFreeboard_m = 0.0;
  double minFreeboardTime_s = 0.0;
  double awashTime_s = 0.0;           // samples with freeboard < 0, times the output interval
  double lightHiddenFraction = 0.0;   // share of the samples with the tilt past the divergence
  double maxWettedFraction = 0.0;
};

class SparTrack {
 public:
  explicit SparTrack(TimeWindow window = {});

  // Every frame of the run, in time order. Throws std::invalid_argument for a frame without
  // a spar's record.
  void add(const Frame& frame);

  SparMotion motion(double sampleInterval_s, double stormDuration_s) const;

  // The whole run, for the figures.
  const std::vector<double>& time_s() const { return time_s_; }
  const std::vector<double>& tilt_deg() const { return tilt_deg_; }
  const std::vector<double>& heelDirection_deg() const { return heelDirection_deg_; }
  const std::vector<double>& freeboard_m() const { return freeboard_m_; }
  const TimeWindow& window() const { return window_; }

 private:
  TimeWindow window_;
  std::vector<double> time_s_, tilt_deg_, heelDirection_deg_, freeboard_m_;
  std::vector<double> windowTilt_deg_;
  long windowSamples_ = 0, windowAwash_ = 0, windowHidden_ = 0;
  RunningStatistics windowTiltStatistics_;
  double maxTiltTime_s_ = 0.0, maxTiltHeelDirection_deg_ = 0.0;
  double minFreeboard_m_ = 0.0, minFreeboardTime_s_ = 0.0, maxWettedFraction_ = 0.0;
};

}  // namespace buoysim
