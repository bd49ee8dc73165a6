// The rope profile family (the paper's Fig. 6): one mean profile per run, optionally with
// the band swept over a wave period, surface, seabed and clump markers.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "plot/figure_writer.hpp"
#include "plot/profile_drawing.hpp"
#include "analysis/profile_envelope.hpp"

namespace buoysim {

struct ProfileSeries {
  std::string label;                      // legend text, e.g. "U = 0.30 m/s"
  std::vector<double> x_m;                // horizontal (X or s), node 0 = buoy ... last = anchor
  std::vector<double> z_down_m;           // Z positive down
  std::optional<ProfileEnvelope> envelope;  // per-node extremes over a wave period
  std::vector<std::size_t> clumpNodes;    // nodes carrying a clump mass
};

struct ProfileFamilyFigure {
  std::string title;        // the conditions, e.g. "Mean rope profiles, H = 1 m, T = 10 s"
  double waterDepth_m = 60.0;
  ProfileHorizontal horizontal;  // what the series' x_m are: X by default
  std::vector<ProfileSeries> series;
  bool equalAspect = false;
  std::string clumpLabel = "Clump mass";
  std::string envelopeLabel = "Swept over one wave period";
  std::vector<std::string> notes;  // lines of text under the legend's entries
};

// Writes <name>.png/.svg and <name>.csv with columns series, node, x_m, z_down_m,
// x_min_m, x_max_m, z_min_down_m, z_max_down_m (envelope cells empty without one), clump;
// s_m, s_min_m and s_max_m for x_m, x_min_m and x_max_m in a plane other than X.
FigureFiles writeProfileFamilyFigure(const FigureOutput& output, const ProfileFamilyFigure& figure);

}  // namespace buoysim
