// The profiles' plane against lines whose answer is known: a straight line along any
// heading lies in its plane at its own distances, +X gives X bit for bit, the off-plane
// sign follows "+ to the right of the heading" (X north, Y east), a buoy on the anchor's
// vertical falls back to the current and then to +X, and the threshold of a line that
// leaves the plane.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "analysis/profile_plane.hpp"

namespace buoysim {
namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

MooringSite siteAt(double anchorX_m, double anchorY_m) {
  MooringSite site;
  site.anchorX_m = anchorX_m;
  site.anchorY_m = anchorY_m;
  return site;
}

TEST(ProfilePlane, StraightLineAlongAnyHeadingLiesInItsPlaneAtItsDistances) {
  for (double heading_deg : {0.0, 47.0, 90.0, 181.5, 300.0}) {
    const MooringSite site = siteAt(3.0, -2.0);
    std::vector<double> x, y, distance;
    for (int i = 0; i <= 10; ++i) {  // node 0 = buoy, 50 m out; node 10 = anchor
      const double d = 50.0 - 5.0 * i;
      distance.push_back(d);
      x.push_back(site.anchorX_m + d * std::cos(radians(heading_deg)));
      y.push_back(site.anchorY_m + d * std::sin(radians(heading_deg)));
    }
    const ProfilePlane plane = profilePlaneThrough(site, x.front(), y.front());
    EXPECT_EQ(plane.source, PlaneHeadingSource::Buoy);
    EXPECT_NEAR(plane.heading_deg(), heading_deg, 1e-9) << heading_deg;
    const PlaneCoordinates c = planeCoordinates(plane, x, y);
    for (std::size_t i = 0; i < x.size(); ++i) {
      EXPECT_NEAR(c.along_m[i], distance[i], 1e-12) << heading_deg << "° node " << i;
      EXPECT_NEAR(c.offPlane_m[i], 0.0, 1e-12) << heading_deg << "° node " << i;
      // And back: the point at (s, 0) is the node.
      EXPECT_NEAR(plane.x_m(c.along_m[i], c.offPlane_m[i]), x[i], 1e-12);
      EXPECT_NEAR(plane.y_m(c.along_m[i], c.offPlane_m[i]), y[i], 1e-12);
    }
  }
}

// The 2-D figures stay as they were: along +X, s is X to the last bit.
TEST(ProfilePlane, AlongPlusXTheDistanceIsXExactly) {
  const ProfilePlane plane = profilePlaneThrough(MooringSite{}, 46.828787869877, 0.0);
  EXPECT_TRUE(plane.isPlusX());
  EXPECT_EQ(plane.heading_deg(), 0.0);
  for (double x : {46.828787869877, 12.3456789, 1e-7, 0.0}) {
    EXPECT_EQ(plane.along_m(x, 0.0), x);
    EXPECT_EQ(plane.offPlane_m(x, 0.0), 0.0);
  }
  // A buoy towards -X gives the plane 180°, where s is the distance from the anchor.
  const ProfilePlane back = profilePlaneThrough(MooringSite{}, -30.0, 0.0);
  EXPECT_FALSE(back.isPlusX());
  EXPECT_EQ(back.heading_deg(), 180.0);
  EXPECT_EQ(back.along_m(-30.0, 0.0), 30.0);
}

// X north, Y east: facing north, east is to the right; facing east, south (-X) is.
TEST(ProfilePlane, OffPlaneIsPositiveToTheRightOfTheHeading) {
  const ProfilePlane north = profilePlaneThrough(MooringSite{}, 40.0, 0.0);
  EXPECT_DOUBLE_EQ(north.offPlane_m(20.0, 3.0), 3.0);
  EXPECT_DOUBLE_EQ(north.offPlane_m(20.0, -3.0), -3.0);
  const ProfilePlane east = profilePlaneThrough(MooringSite{}, 0.0, 40.0);
  EXPECT_NEAR(east.heading_deg(), 90.0, 1e-12);
  EXPECT_DOUBLE_EQ(east.offPlane_m(-2.0, 20.0), 2.0);
  EXPECT_DOUBLE_EQ(east.along_m(-2.0, 20.0), 20.0);
}

TEST(ProfilePlane, BuoyOnTheAnchorsVerticalFallsBackToTheCurrentThenPlusX) {
  MooringSite site = siteAt(1.0, 2.0);
  site.fallbackDirection_deg = 60.0;
  const ProfilePlane current = profilePlaneThrough(site, 1.0 + 0.5 * kOnAnchorVertical_m, 2.0);
  EXPECT_EQ(current.source, PlaneHeadingSource::Current);
  EXPECT_NEAR(current.heading_deg(), 60.0, 1e-12);
  site.fallbackDirection_deg.reset();
  const ProfilePlane plusX = profilePlaneThrough(site, 1.0, 2.0);
  EXPECT_EQ(plusX.source, PlaneHeadingSource::PlusX);
  EXPECT_TRUE(plusX.isPlusX());
  // Just beyond the tolerance the buoy gives the heading.
  const ProfilePlane buoy = profilePlaneThrough(site, 1.0, 2.0 - 2.0 * kOnAnchorVertical_m);
  EXPECT_EQ(buoy.source, PlaneHeadingSource::Buoy);
  EXPECT_NEAR(buoy.heading_deg(), 270.0, 1e-9);
}

// A line whose lower half turns 90° with depth (as a current turning with depth pulls it)
// leaves the plane through the anchor and its buoy; 0.5 % of the depth or 0.1 m decides.
TEST(ProfilePlane, TwistedLineLeavesThePlane) {
  std::vector<double> x = {40.0, 30.0, 20.0, 10.0, 5.0, 0.0};
  std::vector<double> y = {10.0, 12.0, 12.0, 9.0, 5.0, 0.0};
  const ProfilePlane plane = profilePlaneThrough(MooringSite{}, x.front(), y.front());
  const PlaneCoordinates c = planeCoordinates(plane, x, y);
  double worst_m = 0.0;
  for (double off : c.offPlane_m) worst_m = std::max(worst_m, std::abs(off));
  EXPECT_NEAR(c.offPlane_m.front(), 0.0, 1e-12);
  EXPECT_GT(worst_m, 5.0);
  EXPECT_TRUE(leavesPlane(worst_m, 60.0));

  EXPECT_DOUBLE_EQ(offPlaneThreshold_m(60.0), 0.3);
  EXPECT_DOUBLE_EQ(offPlaneThreshold_m(10.0), 0.1);  // 0.05 m would be less than 0.1 m
  EXPECT_FALSE(leavesPlane(0.29, 60.0));
  EXPECT_TRUE(leavesPlane(0.31, 60.0));
  EXPECT_FALSE(leavesPlane(0.1, 10.0));
}

TEST(ProfilePlane, RejectsRaggedOrNonFiniteInput) {
  const std::vector<double> x = {1.0, 2.0}, y = {0.0};
  EXPECT_THROW(planeCoordinates(ProfilePlane{}, x, y), std::invalid_argument);
  EXPECT_THROW(profilePlaneThrough(MooringSite{}, std::nan(""), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace buoysim
