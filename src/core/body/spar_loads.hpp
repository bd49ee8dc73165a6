// The loads on a spar from the water, the air and gravity (MODEL.md "The buoy as a rigid
// body"), strip by strip like OrcaFlex's spar buoy, as a force and a moment about the padeye,
// with the added mass the water's strips and faces carry.
//   - hydrostatics: rho g (pi D^2 / 4) ds upward on every wet strip at the strip, which
//     integrates the hydrostatic pressure on a closed cylinder, plus the waterplane moment
//     rho g (pi D_wl^4 / 64) sin(tilt) of the pierced cylinder, which strips on the axis miss
//     (the I_wp / V term of GM);
//   - per wet strip, Morison: normal drag 1/2 rho C_dn D |w_n| w_n ds, Froude-Krylov with the
//     added mass's share of the water's acceleration rho (pi D^2 / 4)(1 + C_an) du_n/dt ds, and
//     the added mass rho C_an (pi D^2 / 4) ds across the axis;
//   - per wet face: axial drag 1/2 rho C_da A_f |w_a| w_a, the waves' dynamic pressure along
//     the axis (Froude-Krylov in heave) beyond the instantaneous surface's head that the strips'
//     buoyancy carries, (p_d - rho g eta) A_f, so that buoyancy and face together give the
//     linear wave's p_d A_f; axial added mass C_aa rho |D^3 - d^3| / 6 and its share of the
//     water's axial acceleration;
//   - per dry strip, the wind's normal drag 1/2 rho_air C_dn D |w_n| w_n ds, and on the
//     superstructure 1/2 rho_air C_s A_s |w| w at its centre height;
//   - the weight m g at the centre of mass.
// The waterline is where the axis pierces the surface (spar_waterline.hpp): the strips below it
// are wet, and the strip that holds it is cut there, so that the loads vary smoothly with the
// pose. Water kinematics are the sea's at the wet part's midpoint (Wheeler or clamp, as for the
// line), every point of the axis stretched with the elevation where the axis pierces the surface
// (spar_water.hpp: the strips and faces along the axis in one pass).
// The sums: every point force F at height s adds F and (s - s_P) F, whose cross product with e
// is its moment about the padeye; a strip's added mass mu (I - e e^T) at arm l = s - s_P adds
// mu, mu l and mu l^2, and a face's mu_a e e^T (its arm along the axis gives it no moment):
//   A = [sum mu (I - e e^T) + sum mu_a e e^T,  -(sum mu l) [e]x;  (sum mu l) [e]x,  (sum mu l^2) (I - e e^T)],
// the strips' point masses [T, -T [d]x; [d]x T, -[d]x T [d]x] at d = l e summed, with
// (I - e e^T) [e]x = [e]x and [e]x [e]x = e e^T - I.
#pragma once

#include <Eigen/Core>

#include "core/body/spar_pose.hpp"
#include "core/body/spar_water.hpp"
#include "core/sea/ocean.hpp"
#include "core/sea/wind.hpp"

namespace buoysim {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

struct SparLoad {
  Vec6 load = Vec6::Zero();            // force (N) and moment (N m) about the padeye
  Mat6 addedMass = Mat6::Zero();       // about the padeye, on (padeye acceleration, angular acceleration)
  double waterline_m = 0.0;            // height of the axis's waterline above the keel, in [0, L]
  double submergedVolume_m3 = 0.0;     // of the hull, by strips on the axis
};

// The loads at `pose` with the sea's motion at the hull as `water` holds it (sampled at this pose,
// or held from a nearby one: spar_water.hpp); the ocean gives the water's density and gravity,
// and the waterline is cut at the elevation water holds.
SparLoad sparLoad(const SparModel& spar, const Ocean& ocean, const SparWater& water, const Wind& wind,
                  const SparPose& pose);
// The same with the sea sampled at this pose and time (statics, tests).
SparLoad sparLoad(const SparModel& spar, const Ocean& ocean, const Wind& wind, double t_s, const SparPose& pose);

}  // namespace buoysim
