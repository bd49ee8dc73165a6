// A snapshot of the system at one output time: what outputs, the renderer and the figures
// consume. A read-only value type; it holds no reference to the simulation.
#pragma once

#include <array>
#include <optional>
#include <vector>

namespace buoysim {

struct Frame {
  double time_s = 0.0;
  // Node positions, node 0 = buoy (bottom of the cylinder) ... node n = anchor. X, Y
  // horizontal, Z down (MODEL.md, "Three dimensions").
  std::vector<double> nodeX_m;
  std::vector<double> nodeY_m;
  std::vector<double> nodeZ_m;
  std::vector<double> nodeVelocityX_m_s;  // node velocities, same order and frame
  std::vector<double> nodeVelocityY_m_s;
  std::vector<double> nodeVelocityZ_m_s;
  std::vector<double> elementTension_N;  // n entries, element e joins node e and e+1
  std::vector<double> elementStrain;     // n entries
  double buoyDraft_m = 0.0;         // s, clamped to [0, H_b]
  double surfaceElevation_m = 0.0;  // eta at the buoy's (X, Y), positive up
  // A prescribed top: the line's load on the fairlead (X, Y, Z down; N); zero for a buoy.
  std::array<double, 3> fairleadForce_N{0.0, 0.0, 0.0};
  // A sinker (node n): the distance it has been dragged over the bed so far, and the bed's
  // normal push on it (0 while the line lifts it off). Zero for a fixed anchor.
  double sinkerDragDistance_m = 0.0;
  double sinkerBedForce_N = 0.0;

  // A spar (buoy.model: spar; node 0 is then its padeye): its attitude and what follows from it
  // (MODEL.md "The buoy as a rigid body", outputs). Absent for the point buoy.
  struct Spar {
    std::array<double, 3> angles_rad{0.0, 0.0, 0.0};  // roll, pitch, yaw (core/body/spar_pose.hpp)
    std::array<double, 3> keel_m{0.0, 0.0, 0.0};      // the keel's centre, X, Y, Z down
    std::array<double, 3> axis{0.0, 0.0, -1.0};       // e, up the hull, in X, Y, Z down
    double tilt_deg = 0.0;            // of the axis from the vertical
    double heelDirection_deg = 0.0;   // where the axis leans to, from +X towards +Y; 0 when upright
    double freeboard_m = 0.0;         // the deck rim's lowest point above the local water; < 0 awash
    double wettedFraction = 0.0;      // the hull's submerged volume over its volume
    double lightHeight_m = 0.0;       // the lantern above the water under it
    bool lightVisible = true;         // the beam still reaches the horizon: tilt <= vertical divergence
  };
  std::optional<Spar> spar;

  double topTension_N() const { return elementTension_N.empty() ? 0.0 : elementTension_N.front(); }
  double anchorTension_N() const { return elementTension_N.empty() ? 0.0 : elementTension_N.back(); }
  int nodeCount() const { return static_cast<int>(nodeX_m.size()); }
};

}  // namespace buoysim
