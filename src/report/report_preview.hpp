// The first pass of the report layout: the same deterministic simulation run once over
// the video window before any frame is drawn, keeping only what the panels must know in
// advance — the top-tension trace of the whole window (drawn muted ahead of the cursor)
// and the extents that fix the panels' axes, so that they stay still for the whole video —
// and the vertical plane the profile panel is drawn in: through the anchor and the buoy's
// mean position over the window, as the run's profile figures (analysis/profile_plane.hpp).
// At RTF ~1000 this costs well under a second for the default minute of video.
#pragma once

#include <functional>
#include <vector>

#include "analysis/profile_plane.hpp"
#include "core/frame.hpp"
#include "core/model.hpp"
#include "core/model_def.hpp"
#include "core/state.hpp"
#include "plot/plot_axes.hpp"

namespace buoysim {

class ReportPreview {
 public:
  // site: the anchor, and the heading for a buoy on its vertical (mooringSiteOf).
  explicit ReportPreview(MooringSite site = {});

  // Keeps the frame's horizontal node positions and appends its top tension to the trace.
  void add(const Frame& frame);

  const std::vector<double>& time_s() const { return time_s_; }
  const std::vector<double>& topTension_N() const { return topTension_N_; }
  bool empty() const { return time_s_.empty(); }
  // Through the anchor and the buoy's mean position over the window (the site's fallback
  // before any frame).
  ProfilePlane plane() const;
  // Every node's distance s along plane() over the window (the profile panel's horizontal
  // axis; it adds s = 0 itself).
  AxisRange along_m() const;
  // The trace's tensions with 10 % of their span either side (at least 0.05 kN).
  AxisRange tension_kN() const;

 private:
  MooringSite site_;
  std::vector<double> time_s_;
  std::vector<double> topTension_N_;
  // Every node of every frame, frame after frame: s needs the plane, which the mean fixes
  // only at the end (a minute of video is about a megabyte).
  std::vector<double> nodeX_m_;
  std::vector<double> nodeY_m_;
  double sumBuoyX_m_ = 0.0;
  double sumBuoyY_m_ = 0.0;
};

// Simulates from start through the frame times and gathers the preview. Stops early, with
// what it has, when keepGoing returns false (an interrupt) or the run fails: the second
// pass then meets the same stop and reports it.
ReportPreview previewReport(const Model& model, const SimulationDef& simulation, const State& start,
                            const std::vector<double>& frameTimes_s, const std::function<bool()>& keepGoing);

}  // namespace buoysim
