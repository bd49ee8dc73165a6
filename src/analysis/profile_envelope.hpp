// The envelope of rope profiles over a time window (a wave period, or a run so far):
// per node, the extremes of X and Z. Drawn as the band the rope sweeps across itself.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace buoysim {

struct ProfileEnvelope {
  std::vector<double> xMin_m;
  std::vector<double> xMax_m;
  std::vector<double> zMin_down_m;  // Z positive down
  std::vector<double> zMax_down_m;

  // Widens the envelope to include one profile (node 0 = buoy ... anchor). The first
  // profile sets the node count; a later one with another count throws.
  void include(std::span<const double> x_m, std::span<const double> z_down_m);
  std::size_t nodeCount() const { return xMin_m.size(); }
  bool empty() const { return xMin_m.empty(); }
  // Throws std::invalid_argument unless the four arrays have one equal length.
  void validate() const;
};

// The closed outline of the swept band: at each node the envelope's box is projected on
// the normal of the curve through the box centres; the outline runs down one side and up
// the other. xPerZ_px is the ratio of the plot's pixels per metre in X to those in Z, so
// "normal" means normal on the page.
struct EnvelopeOutline {
  std::vector<double> x_m;
  std::vector<double> z_down_m;
};
EnvelopeOutline envelopeOutline(const ProfileEnvelope& envelope, double xPixelsPerZPixel);

}  // namespace buoysim
