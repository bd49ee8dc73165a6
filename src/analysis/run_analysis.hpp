// What the figures of one run need, accumulated frame by frame (a FrameSink): tension
// statistics per element over the analysis window (the range graph), the time-averaged
// node positions (the mean profile), the buoy's and a sinker's tracks (the watch circle), the
// envelope of the profiles over the last wave period of the window, and the top and anchor
// tension traces of the whole run. The profiles are drawn in the vertical plane through the
// anchor and the buoy's mean position (analysis/profile_plane.hpp): planeProfile().
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "analysis/frame_track.hpp"
#include "analysis/spar_track.hpp"
#include "analysis/profile_envelope.hpp"
#include "analysis/profile_plane.hpp"
#include "analysis/statistics.hpp"
#include "analysis/time_window.hpp"
#include "core/frame.hpp"
#include "core/model/model.hpp"
#include "core/model/model_def.hpp"

namespace buoysim {

struct AnalysisWindow {
  double start_s = 100.0;          // statistics and mean profile over [start_s, end_s]
  double end_s = 600.0;
  double envelopeStart_s = 590.0;  // the envelope over [envelopeStart_s, end_s]

  TimeWindow statistics() const { return {start_s, end_s}; }
  TimeWindow envelope() const { return {envelopeStart_s, end_s}; }
};

// The project's window (analysis_start_s to the end of the run) with the envelope over
// the last wave period, or over the whole window without waves or when the window is
// shorter than a period.
AnalysisWindow analysisWindowFor(const SimulationDef& simulation, const WaveDef& waves);

// The model's anchor and water depth, and the surface current's direction (none when the
// surface is still) for a buoy on the anchor's vertical.
MooringSite mooringSiteOf(const Model& model);

// The mean line as the profile figures draw it: in the plane's coordinates (s, Z), with the
// envelope in the same coordinates, and how far the line strays from that plane.
struct PlaneProfile {
  ProfilePlane plane;
  std::vector<double> along_m;     // s of each node of the mean profile (node 0 = buoy)
  std::vector<double> offPlane_m;  // + to the right of the plane's heading
  std::vector<double> z_down_m;
  ProfileEnvelope envelope;        // extremes of (s, Z) per node over the envelope window
  // The same window seen from above: its x fields hold s, its z fields the off-plane distance.
  ProfileEnvelope planEnvelope;
  double maxAbsOffPlaneMean_m = 0.0;  // over the mean profile
  double maxAbsOffPlane_m = 0.0;   // over the mean profile and every frame of the envelope
  double offPlaneThreshold_m = 0.0;
  bool leavesPlane = false;        // maxAbsOffPlane_m > offPlaneThreshold_m
};

// The closed outline of the band the line sweeps over the envelope window, seen from above
// (planEnvelope's outline in X, Y); empty without an envelope.
struct PlanOutline {
  std::vector<double> x_m;
  std::vector<double> y_m;
};
PlanOutline sweptPlanOutline(const PlaneProfile& profile);

class RunAnalysis {
 public:
  RunAnalysis(AnalysisWindow window, MooringSite site);

  // FrameSink-compatible: accumulates the frame and asks for more.
  bool operator()(const Frame& frame);
  void add(const Frame& frame);

  const AnalysisWindow& window() const { return window_; }
  std::size_t windowSampleCount() const { return track_.size(); }

  // Whole run, one entry per frame.
  const std::vector<double>& time_s() const { return run_.time_s(); }
  const std::vector<double>& topTension_N() const { return run_.topTension_N(); }
  const std::vector<double>& anchorTension_N() const { return run_.anchorTension_N(); }

  // Over the window; element e joins node e and e + 1.
  const std::vector<RunningStatistics>& elementTension() const { return elementTension_; }
  std::vector<double> elementMinTension_N() const;
  std::vector<double> elementMeanTension_N() const;
  std::vector<double> elementMaxTension_N() const;
  const RunningStatistics& topTension() const { return topStatistics_; }
  const RunningStatistics& anchorTension() const { return anchorStatistics_; }

  // Time-averaged node positions (node 0 = buoy, Z down); empty before the window.
  std::vector<double> meanNodeX_m() const;
  std::vector<double> meanNodeY_m() const;
  std::vector<double> meanNodeZ_m() const;

  // The buoy's horizontal track (node 0) over the window, one entry per window sample.
  const std::vector<double>& trackTime_s() const { return track_.time_s(); }
  const std::vector<double>& trackX_m() const { return track_.buoyX_m(); }
  const std::vector<double>& trackY_m() const { return track_.buoyY_m(); }
  // The bottom node's (node n) over the same samples: a sinker's track.
  const std::vector<double>& bottomTrackX_m() const { return track_.bottomX_m(); }
  const std::vector<double>& bottomTrackY_m() const { return track_.bottomY_m(); }

  // A spar's attitude over the run (frames with Frame::spar); null for a point buoy.
  const SparTrack* spar() const { return spar_ ? &*spar_ : nullptr; }

  const MooringSite& site() const { return site_; }
  // The plane through the anchor and the buoy's mean position (+X, or the site's fallback,
  // before the window) and the mean line and envelope in it; empty profiles before the window.
  PlaneProfile planeProfile() const;

 private:
  AnalysisWindow window_;
  MooringSite site_;
  FrameTrack run_;    // every frame
  std::optional<SparTrack> spar_;  // every frame, with a spar
  FrameTrack track_;  // the frames of the window
  std::vector<RunningStatistics> elementTension_;
  RunningStatistics topStatistics_;
  RunningStatistics anchorStatistics_;
  std::vector<double> sumNodeX_m_;
  std::vector<double> sumNodeY_m_;
  std::vector<double> sumNodeZ_m_;
  // Every node of every frame of the envelope window: the envelope is taken in the plane,
  // which the mean position fixes only at the end (a wave period of frames; the whole window
  // without waves).
  FrameTrack envelope_;
};

}  // namespace buoysim
