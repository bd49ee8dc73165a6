// The first pass of a video: the same deterministic simulation run once over the video
// window before any frame is drawn, keeping only what the pictures must know in advance —
// where the buoy goes (the extremes of its track, which the camera frames, and its watch
// circle, which the plan view draws on the water and the report's plan inset shows), the
// largest tension of any element (which the rope's colour scale must hold), the
// top-tension trace of the whole window (drawn muted ahead of the cursor) and the extents
// that fix the report panels' axes, so that they stay still for the whole video — and the
// vertical plane the profile panel is drawn in: through the anchor and the buoy's mean
// position over the window, as the run's profile figures (analysis/profile_plane.hpp).
// At RTF ~1000 this costs well under a second for the default minute of video.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "analysis/frame_track.hpp"
#include "analysis/profile_plane.hpp"
#include "analysis/watch_circle.hpp"
#include "core/frame.hpp"
#include "core/model/model.hpp"
#include "core/model/model_def.hpp"
#include "core/model/state.hpp"
#include "core/vec3.hpp"
#include "plot/plot_axes.hpp"

namespace buoysim {

class ReportPreview {
 public:
  // site: the anchor, and the heading for a buoy on its vertical (mooringSiteOf).
  explicit ReportPreview(MooringSite site = {});

  // Keeps the frame's node positions, appends its top tension to the trace and widens the
  // largest tension by its elements' (a frame without nodes is passed over).
  void add(const Frame& frame);

  const std::vector<double>& time_s() const { return frames_.time_s(); }
  const std::vector<double>& topTension_N() const { return frames_.topTension_N(); }
  bool empty() const { return frames_.empty(); }
  // Through the anchor and the buoy's mean position over the window (the site's fallback
  // before any frame).
  ProfilePlane plane() const;
  // Every node's distance s along plane() over the window (the profile panel's horizontal
  // axis; it adds s = 0 itself).
  AxisRange along_m() const;
  // The trace's tensions with 10 % of their span either side (at least 0.05 kN).
  AxisRange tension_kN() const;
  // The largest tension of any element in any frame (0 before any frame).
  double largestTension_N() const { return largestTension_N_; }
  // The plan inset's extents: every node of every frame and the anchor, east (Y) and
  // north (X), with 8 % of the larger span either side.
  AxisRange planEast_m() const;
  AxisRange planNorth_m() const;
  // The buoy's track (node 0) over the window, frame by frame.
  const std::vector<double>& buoyX_m() const { return frames_.buoyX_m(); }
  const std::vector<double>& buoyY_m() const { return frames_.buoyY_m(); }
  // Node 0 (X, Y, Z down) at the frames where the buoy reaches furthest in each of eight
  // horizontal directions and highest and lowest: a few points that hold the track (none
  // before any frame).
  std::vector<Vec3> buoyExtremes_m() const;
  // The watch circle of the buoy over the window (nullopt before any frame).
  std::optional<WatchCircle> watchCircle() const;

 private:
  MooringSite site_;
  // Every node of every frame: s needs the plane, which the mean fixes only at the end (a
  // minute of video is about a megabyte).
  FrameTrack frames_;
  double largestTension_N_ = 0.0;
};

// Simulates from start through the frame times and gathers the preview. Stops early, with
// what it has, when keepGoing returns false (an interrupt) or the run fails: the second
// pass then meets the same stop and reports it.
ReportPreview previewReport(const Model& model, const SimulationDef& simulation, const State& start,
                            const std::vector<double>& frameTimes_s, const std::function<bool()>& keepGoing);

}  // namespace buoysim
