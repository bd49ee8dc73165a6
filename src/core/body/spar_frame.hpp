// What a frame records of a spar (MODEL.md "The buoy as a rigid body", outputs): its attitude,
// tilt and heel direction, the deck's freeboard, the wetted share of the hull, the lantern's
// height and whether its beam still reaches the horizon.
//   - tilt = acos(e . up); the heel direction is the bearing of e's horizontal part;
//   - the deck is the top of the widest cylinder (the float): its rim's lowest point lies
//     R sin(tilt) below its centre, towards the heel; the freeboard is that point's height above
//     the water surface there (negative: awash);
//   - the wetted fraction is the strips' submerged volume (spar_loads.hpp) over the hull's;
//   - the light shows at the horizon while the tilt is at most its vertical divergence: its beam,
//     a fan of that half-angle about the lantern's horizontal plane, is then tilted by the tilt
//     at most, towards the heel.
#pragma once

#include "core/body/spar_loads.hpp"
#include "core/frame.hpp"

namespace buoysim {

Frame::Spar sparFrame(const SparModel& spar, const Ocean& ocean, double t_s, const SparPose& pose, const SparLoad& load);

// The deck: the top of the widest cylinder (the first of equal ones from the top).
const SparCylinder& sparDeck(const SparModel& spar);

}  // namespace buoysim
