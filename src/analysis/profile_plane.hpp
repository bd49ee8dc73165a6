// The vertical plane a run's rope profiles are drawn in (issue 9): through the anchor and
// the buoy's mean position. Frame of MODEL.md "Three dimensions": X, Y horizontal, seen
// from above +Y is 90° clockwise from +X (X north, Y east), Z down; a direction is
// measured from +X towards +Y. A scene along +X has the plane +X, where the in-plane
// coordinate s is X itself (the anchor sits at X = Y = 0), so 2-D figures are unchanged.
// Plain numbers in, plain numbers out: no simulation core, no plotting.
#pragma once

#include <optional>
#include <span>
#include <vector>

namespace buoysim {

// A buoy closer than this to the anchor's vertical gives the plane no heading of its own.
inline constexpr double kOnAnchorVertical_m = 1.0e-3;

// What the plane needs besides the buoy's mean position.
struct MooringSite {
  double anchorX_m = 0.0;
  double anchorY_m = 0.0;
  double waterDepth_m = 60.0;  // h: scales the off-plane threshold
  // The plane's heading when the buoy sits on the anchor's vertical: the surface current's
  // direction (deg, towards), none without a current (then +X).
  std::optional<double> fallbackDirection_deg;
};

enum class PlaneHeadingSource {
  Buoy,     // from the anchor towards the buoy's mean position
  Current,  // the buoy on the anchor's vertical: the surface current's direction
  PlusX,    // neither: +X
};

struct ProfilePlane {
  double anchorX_m = 0.0;
  double anchorY_m = 0.0;
  double headingX = 1.0;  // unit horizontal vector of the plane's heading
  double headingY = 0.0;
  PlaneHeadingSource source = PlaneHeadingSource::PlusX;

  // s: the signed horizontal distance from the anchor along the heading.
  double along_m(double x_m, double y_m) const {
    return (x_m - anchorX_m) * headingX + (y_m - anchorY_m) * headingY;
  }
  // Signed horizontal distance from the plane, + to the right (towards heading + 90°).
  double offPlane_m(double x_m, double y_m) const {
    return (y_m - anchorY_m) * headingX - (x_m - anchorX_m) * headingY;
  }
  // The point at distance along_m along the plane and offPlane_m to its right.
  double x_m(double along_m, double offPlane_m) const {
    return anchorX_m + along_m * headingX - offPlane_m * headingY;
  }
  double y_m(double along_m, double offPlane_m) const {
    return anchorY_m + along_m * headingY + offPlane_m * headingX;
  }
  // From +X towards +Y, in [0, 360).
  double heading_deg() const;
  // Exactly +X: s is then X - anchorX bit for bit, and the figures say "X".
  bool isPlusX() const { return headingX == 1.0 && headingY == 0.0; }
};

// The plane through the anchor and the buoy's mean position (buoyX_m, buoyY_m); for a buoy
// within kOnAnchorVertical_m of the anchor's vertical, the site's fallback direction, then +X.
ProfilePlane profilePlaneThrough(const MooringSite& site, double buoyX_m, double buoyY_m);

// A profile in the plane, node by node.
struct PlaneCoordinates {
  std::vector<double> along_m;     // s
  std::vector<double> offPlane_m;  // + to the right of the heading
};
// Throws std::invalid_argument unless x_m and y_m have one length.
PlaneCoordinates planeCoordinates(const ProfilePlane& plane, std::span<const double> x_m,
                                  std::span<const double> y_m);

// The line leaves the plane when a node of its mean profile or of its envelope lies
// farther from it than 0.5 % of the water depth or 0.1 m, whichever is larger: below that
// the projection on the plane is the line as drawn (a pixel or two of a figure).
inline constexpr double kOffPlaneDepthFraction = 0.005;
inline constexpr double kOffPlaneMinimum_m = 0.1;
double offPlaneThreshold_m(double waterDepth_m);
bool leavesPlane(double maxAbsOffPlane_m, double waterDepth_m);

}  // namespace buoysim
