#include "analysis/spar_track.hpp"

#include <stdexcept>

#include "analysis/extreme_statistics.hpp"

namespace buoysim {

SparTrack::SparTrack(TimeWindow window) : window_(window) {}

void SparTrack::add(const Frame& frame) {
  if (!frame.spar) throw std::invalid_argument("spar track: a frame without a spar's attitude");
  const Frame::Spar& spar = *frame.spar;
  time_s_.push_back(frame.time_s);
  tilt_deg_.push_back(spar.tilt_deg);
  heelDirection_deg_.push_back(spar.heelDirection_deg);
  freeboard_m_.push_back(spar.freeboard_m);
  if (!window_.contains(frame.time_s)) return;
  if (windowSamples_ == 0 || spar.tilt_deg > windowTiltStatistics_.max()) {
    maxTiltTime_s_ = frame.time_s;
    maxTiltHeelDirection_deg_ = spar.heelDirection_deg;
  }
  if (windowSamples_ == 0 || spar.freeboard_m < minFreeboard_m_) {
    minFreeboard_m_ = spar.freeboard_m;
    minFreeboardTime_s_ = frame.time_s;
  }
  if (windowSamples_ == 0 || spar.wettedFraction > maxWettedFraction_) maxWettedFraction_ = spar.wettedFraction;
  windowTiltStatistics_.add(spar.tilt_deg);
  windowTilt_deg_.push_back(spar.tilt_deg);
  ++windowSamples_;
  if (spar.freeboard_m < 0.0) ++windowAwash_;
  if (!spar.lightVisible) ++windowHidden_;
}

SparMotion SparTrack::motion(double sampleInterval_s, double stormDuration_s) const {
  SparMotion motion;
  motion.windowSamples = windowSamples_;
  if (windowSamples_ == 0) return motion;
  motion.tilt_deg = windowTiltStatistics_;
  motion.maxTiltTime_s = maxTiltTime_s_;
  motion.maxTiltHeelDirection_deg = maxTiltHeelDirection_deg_;
  const Upcrossings crossings = meanUpcrossings(windowTilt_deg_, sampleInterval_s);
  motion.tiltUpcrossings = crossings.count;
  motion.tiltZeroUpcrossingPeriod_s = crossings.meanPeriod_s;
  motion.mostProbableMaximumTilt_deg =
      rayleighMostProbableMaximum(windowTiltStatistics_.mean(), windowTiltStatistics_.standardDeviation(),
                                  crossings.meanPeriod_s, stormDuration_s);
  motion.minFreeboard_m = minFreeboard_m_;
  motion.minFreeboardTime_s = minFreeboardTime_s_;
  motion.awashTime_s = static_cast<double>(windowAwash_) * sampleInterval_s;
  motion.lightHiddenFraction = static_cast<double>(windowHidden_) / static_cast<double>(windowSamples_);
  motion.maxWettedFraction = maxWettedFraction_;
  return motion;
}

}  // namespace buoysim
