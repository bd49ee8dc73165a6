#include "analysis/profile_plane.hpp"

#include "core/bearing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace buoysim {

double ProfilePlane::heading_deg() const { return bearing_deg(headingX, headingY); }

ProfilePlane profilePlaneThrough(const MooringSite& site, double buoyX_m, double buoyY_m) {
  if (!std::isfinite(buoyX_m) || !std::isfinite(buoyY_m) || !std::isfinite(site.anchorX_m) ||
      !std::isfinite(site.anchorY_m)) {
    throw std::invalid_argument("profile plane: the anchor or the buoy position is not finite");
  }
  ProfilePlane plane;
  plane.anchorX_m = site.anchorX_m;
  plane.anchorY_m = site.anchorY_m;
  const double dx = buoyX_m - site.anchorX_m;
  const double dy = buoyY_m - site.anchorY_m;
  const double offset_m = std::hypot(dx, dy);
  if (offset_m > kOnAnchorVertical_m) {
    // dy == 0 gives exactly (±1, 0): a scene along +X keeps s == X.
    plane.headingX = dx / offset_m;
    plane.headingY = dy / offset_m;
    plane.source = PlaneHeadingSource::Buoy;
  } else if (site.fallbackDirection_deg && std::isfinite(*site.fallbackDirection_deg)) {
    const double radians = *site.fallbackDirection_deg * (std::numbers::pi / 180.0);
    plane.headingX = std::cos(radians);
    plane.headingY = std::sin(radians);
    plane.source = PlaneHeadingSource::Current;
  }
  return plane;
}

PlaneCoordinates planeCoordinates(const ProfilePlane& plane, std::span<const double> x_m,
                                  std::span<const double> y_m) {
  if (x_m.size() != y_m.size()) {
    throw std::invalid_argument("profile plane: " + std::to_string(x_m.size()) + " x and " +
                                std::to_string(y_m.size()) + " y: need one y per x");
  }
  PlaneCoordinates coordinates;
  coordinates.along_m.reserve(x_m.size());
  coordinates.offPlane_m.reserve(x_m.size());
  for (std::size_t i = 0; i < x_m.size(); ++i) {
    coordinates.along_m.push_back(plane.along_m(x_m[i], y_m[i]));
    coordinates.offPlane_m.push_back(plane.offPlane_m(x_m[i], y_m[i]));
  }
  return coordinates;
}

double offPlaneThreshold_m(double waterDepth_m) {
  return std::max(kOffPlaneDepthFraction * waterDepth_m, kOffPlaneMinimum_m);
}

bool leavesPlane(double maxAbsOffPlane_m, double waterDepth_m) {
  return maxAbsOffPlane_m > offPlaneThreshold_m(waterDepth_m);
}

}  // namespace buoysim
