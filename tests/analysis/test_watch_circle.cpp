// The watch circle against tracks whose answer is known: a buoy going round a circle, a
// handful of points with integer distances (the percentile rule), bearings in every
// quadrant and across north, and the input errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "analysis/watch_circle.hpp"

namespace buoysim {
namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

struct Track {
  std::vector<double> time_s, x_m, y_m;
  void add(double t, double x, double y) {
    time_s.push_back(t);
    x_m.push_back(x);
    y_m.push_back(y);
  }
};

struct CircleCase {
  double anchorX_m = 5.0, anchorY_m = -7.0;
  double offset_m = 20.0;      // centre from the anchor
  double bearing_deg = 130.0;  // of the centre from the anchor, +X towards +Y
  double radius_m = 12.0;
  int samples = 7200;
  int farthestSample = 1800;  // the sample on the far side, in the centre's direction
};

// Uniform motion round the circle, one sample every 0.1 s from t = 100 s.
Track circleTrack(const CircleCase& c) {
  const double centreX = c.anchorX_m + c.offset_m * std::cos(radians(c.bearing_deg));
  const double centreY = c.anchorY_m + c.offset_m * std::sin(radians(c.bearing_deg));
  Track track;
  for (int k = 0; k < c.samples; ++k) {
    const double phase =
        radians(c.bearing_deg) + 2.0 * std::numbers::pi * (k - c.farthestSample) / c.samples;
    track.add(100.0 + 0.1 * k, centreX + c.radius_m * std::cos(phase),
              centreY + c.radius_m * std::sin(phase));
  }
  return track;
}

WatchCircle circleOf(const Track& t, double anchorX_m = 0.0, double anchorY_m = 0.0) {
  return computeWatchCircle(t.time_s, t.x_m, t.y_m, anchorX_m, anchorY_m);
}

void expectRelative(double actual, double expected, double tolerance, const char* what) {
  EXPECT_NEAR(actual, expected, tolerance * std::abs(expected)) << what;
}

TEST(WatchCircle, UniformCircleGivesItsCentreRadiusAndFarSide) {
  const CircleCase c;
  const WatchCircle w = circleOf(circleTrack(c), c.anchorX_m, c.anchorY_m);
  const double centreX = c.anchorX_m + c.offset_m * std::cos(radians(c.bearing_deg));
  const double centreY = c.anchorY_m + c.offset_m * std::sin(radians(c.bearing_deg));
  expectRelative(w.meanX_m, centreX, 1e-9, "mean X");
  expectRelative(w.meanY_m, centreY, 1e-9, "mean Y");
  expectRelative(w.meanOffset_m, c.offset_m, 1e-9, "mean offset");
  EXPECT_NEAR(w.meanBearing_deg, c.bearing_deg, 1e-9 * c.bearing_deg);
  expectRelative(w.maxDistance_m, c.offset_m + c.radius_m, 1e-9, "max distance");
  EXPECT_DOUBLE_EQ(w.maxDistanceTime_s, 100.0 + 0.1 * c.farthestSample);
  expectRelative(w.radius95_m, c.radius_m, 1e-9, "radius95");
  EXPECT_EQ(w.samples, c.samples);
}

TEST(WatchCircle, CircleInEveryQuadrant) {
  for (double bearing : {20.0, 110.0, 200.0, 290.0, 359.9, 0.1}) {
    CircleCase c;
    c.bearing_deg = bearing;
    c.anchorX_m = -3.0;
    c.anchorY_m = 40.0;
    const WatchCircle w = circleOf(circleTrack(c), c.anchorX_m, c.anchorY_m);
    EXPECT_NEAR(w.meanBearing_deg, bearing, 1e-9 * 360.0) << bearing;
    expectRelative(w.maxDistance_m, c.offset_m + c.radius_m, 1e-9, "max distance");
    expectRelative(w.radius95_m, c.radius_m, 1e-9, "radius95");
  }
}

// The percentile is numpy's linear rule: distances from the mean 5, 8, 12, 13, 15, 25
// give h = 0.95 x 5 = 4.75, so 15 + 0.75 (25 - 15) = 22.5 (the lower, higher, nearest
// and midpoint rules give 15, 25, 25 and 20).
TEST(WatchCircle, Radius95InterpolatesLinearlyBetweenOrderStatistics) {
  const double meanX = 2.0, meanY = -1.0;
  const double offsets[][2] = {{0, -8}, {12, 0}, {12, -5}, {0, 15}, {0, 5}, {-24, -7}};
  Track track;
  for (int i = 0; i < 6; ++i) track.add(i, meanX + offsets[i][0], meanY + offsets[i][1]);
  const WatchCircle w = circleOf(track);
  EXPECT_EQ(w.meanX_m, meanX);
  EXPECT_EQ(w.meanY_m, meanY);
  EXPECT_DOUBLE_EQ(w.radius95_m, 22.5);
  EXPECT_DOUBLE_EQ(w.maxDistance_m, std::sqrt(22.0 * 22.0 + 8.0 * 8.0));  // (-22, -8)
  EXPECT_EQ(w.maxDistanceTime_s, 5.0);
  EXPECT_DOUBLE_EQ(w.meanOffset_m, std::sqrt(5.0));
}

// 21 points at distances 0, 1, ..., 20 from the mean: h = 0.95 x 20 = 19 falls on d_(19).
TEST(WatchCircle, Radius95OnAnOrderStatistic) {
  Track track;
  track.add(0.0, 0.0, 0.0);
  for (int d = 1; d <= 20; ++d) {
    // North or south of the mean: +1 -2 -3 +4, +5 -6 -7 +8, ... each four sum to 0.
    const double x = (d % 4 == 1 || d % 4 == 0) ? d : -d;
    track.add(d, x, 0.0);
  }
  const WatchCircle w = circleOf(track);
  ASSERT_EQ(w.meanX_m, 0.0);
  EXPECT_EQ(w.radius95_m, 19.0);
  EXPECT_EQ(w.maxDistance_m, 20.0);
}

TEST(WatchCircle, OneSampleHasNoSpread) {
  Track track;
  track.add(3.0, 3.0, 4.0);
  const WatchCircle w = circleOf(track);
  EXPECT_EQ(w.samples, 1);
  EXPECT_EQ(w.radius95_m, 0.0);
  EXPECT_EQ(w.maxDistance_m, 5.0);
  EXPECT_EQ(w.maxDistanceTime_s, 3.0);
  EXPECT_EQ(w.meanOffset_m, 5.0);
}

// Bearings from +X (north) towards +Y (east): a 3-4-5 offset in each quadrant.
TEST(WatchCircle, BearingIsFromNorthTowardsEastInEachQuadrant) {
  const double atan43 = std::atan2(4.0, 3.0) * 180.0 / std::numbers::pi;  // 53.13°
  const struct {
    double x, y, bearing;
  } cases[] = {{3, 4, atan43},
               {-3, 4, 180.0 - atan43},
               {-3, -4, 180.0 + atan43},
               {3, -4, 360.0 - atan43},
               {5, 0, 0.0},
               {0, 5, 90.0},
               {-5, 0, 180.0},
               {0, -5, 270.0}};
  for (const auto& c : cases) {
    Track track;
    // A pair about the offset point, so the mean is the point and not a sample.
    track.add(0.0, 10.0 + c.x - 1.0, -20.0 + c.y + 2.0);
    track.add(1.0, 10.0 + c.x + 1.0, -20.0 + c.y - 2.0);
    const WatchCircle w = circleOf(track, 10.0, -20.0);
    EXPECT_NEAR(w.meanBearing_deg, c.bearing, 1e-12) << c.x << ", " << c.y;
    EXPECT_NEAR(w.meanOffset_m, 5.0, 1e-12);
  }
}

TEST(WatchCircle, BearingJustWestOfNorthStaysBelow360) {
  Track track;
  track.add(0.0, 10.0, -1e-13);
  const WatchCircle w = circleOf(track);
  EXPECT_LT(w.meanBearing_deg, 360.0);
  EXPECT_GT(w.meanBearing_deg, 359.999);
  // So close that the angle plus 360 rounds to 360 itself: that is north, 0.
  Track tiny;
  tiny.add(0.0, 10.0, -1e-300);
  const WatchCircle north = circleOf(tiny);
  EXPECT_GE(north.meanBearing_deg, 0.0);
  EXPECT_LT(north.meanBearing_deg, 360.0);
  EXPECT_EQ(north.meanBearing_deg, 0.0);
}

TEST(WatchCircle, NoOffsetHasBearingZero) {
  Track cross;
  cross.add(0.0, 11.0, 7.0);
  cross.add(1.0, 9.0, 7.0);
  cross.add(2.0, 10.0, 8.0);
  cross.add(3.0, 10.0, 6.0);
  const WatchCircle exact = circleOf(cross, 10.0, 7.0);
  EXPECT_EQ(exact.meanOffset_m, 0.0);
  EXPECT_EQ(exact.meanBearing_deg, 0.0);
  EXPECT_EQ(exact.radius95_m, 1.0);

  // Round the anchor itself: the mean misses it only by round-off, which has no direction.
  CircleCase c;
  c.offset_m = 0.0;
  c.bearing_deg = 250.0;
  c.samples = 999;
  const WatchCircle roundOff = circleOf(circleTrack(c), c.anchorX_m, c.anchorY_m);
  EXPECT_LT(roundOff.meanOffset_m, 1e-12);
  EXPECT_EQ(roundOff.meanBearing_deg, 0.0);
}

TEST(WatchCircle, RejectsBadInput) {
  const std::vector<double> t = {0.0, 1.0, 2.0}, x = {1.0, 2.0, 3.0}, y = {0.0, 0.0, 0.0};
  const std::vector<double> two = {0.0, 1.0}, none;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NO_THROW(computeWatchCircle(t, x, y, 0.0, 0.0));
  EXPECT_THROW(computeWatchCircle(none, none, none, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(computeWatchCircle(t, two, y, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(computeWatchCircle(t, x, two, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(computeWatchCircle(two, x, y, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(computeWatchCircle(t, x, y, nan, 0.0), std::invalid_argument);
  EXPECT_THROW(computeWatchCircle(t, x, y, 0.0, inf), std::invalid_argument);
  const auto withValue = [](std::vector<double> values, std::size_t i, double v) {
    values[i] = v;
    return values;
  };
  EXPECT_THROW(computeWatchCircle(t, withValue(x, 1, nan), y, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(computeWatchCircle(t, x, withValue(y, 2, -inf), 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(computeWatchCircle(withValue(t, 0, nan), x, y, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(computeWatchCircle(withValue(t, 2, 1.0), x, y, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(computeWatchCircle(withValue(t, 2, 0.5), x, y, 0.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace buoysim
