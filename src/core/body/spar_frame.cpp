#include "core/body/spar_frame.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/bearing.hpp"

namespace buoysim {

const SparCylinder& sparDeck(const SparModel& spar) {
  const SparCylinder* deck = &spar.cylinders.front();
  for (const SparCylinder& cylinder : spar.cylinders)
    if (cylinder.diameter_m >= deck->diameter_m) deck = &cylinder;
  return *deck;
}

Frame::Spar sparFrame(const SparModel& spar, const Ocean& ocean, double t_s, const SparPose& pose, const SparLoad& load) {
  Frame::Spar frame;
  const Vec3& e = pose.axis;
  const Vec3 keel = pose.keel_m();
  for (int c = 0; c < 3; ++c) {
    frame.angles_rad[c] = pose.angles_rad[c];
    frame.keel_m[c] = keel[c];
    frame.axis[c] = e[c];
  }
  const double tilt_rad = pose.tilt_rad();
  frame.tilt_deg = tilt_rad * 180.0 / std::numbers::pi;
  // In [0, 360) as bearing_deg gives it, 0 when upright; + 0.0 turns atan2's -0 into 0.
  frame.heelDirection_deg = (horizontalLength(e) > 0.0 ? bearing_deg(e.x(), e.y()) : 0.0) + 0.0;
  // The rim's lowest point: from the deck's centre, the radius along the downward slope of the
  // deck's plane, i.e. along the horizontal heel direction projected onto that plane.
  const SparCylinder& deck = sparDeck(spar);
  const Vec3 centre = pose.point_m(deck.top_m);
  const Vec3 down(0.0, 0.0, 1.0);
  Vec3 slope = down - down.dot(e) * e;  // in the deck's plane, pointing down its slope
  const double slopeLength = slope.norm();
  const Vec3 lowest = slopeLength > 1e-12 ? Vec3(centre + 0.5 * deck.diameter_m * slope / slopeLength) : centre;
  frame.freeboard_m = -lowest.z() - ocean.elevation_m(lowest.x(), lowest.y(), t_s);
  frame.wettedFraction = load.submergedVolume_m3 / spar.volume_m3;
  const Vec3 lantern = pose.point_m(spar.lightHeight_m);
  frame.lightHeight_m = -lantern.z() - ocean.elevation_m(lantern.x(), lantern.y(), t_s);
  frame.lightVisible = tilt_rad <= spar.lightDivergence_rad;
  return frame;
}

}  // namespace buoysim
