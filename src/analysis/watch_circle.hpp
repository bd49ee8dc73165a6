// The watch circle (issue 9): how far the buoy wanders from its anchor over a track, seen
// from above. Frame of MODEL.md "Three dimensions": X and Y horizontal, seen from above +Y
// is 90° clockwise from +X (X north, Y east); a bearing is measured from +X towards +Y.
// Plain numbers in, plain numbers out: no simulation core, no plotting.
#pragma once

#include <span>

namespace buoysim {

// The fraction of the samples the watch-circle radius holds.
inline constexpr double kWatchCircleFraction = 0.95;

struct WatchCircle {
  double maxDistance_m = 0.0;      // largest horizontal distance of the buoy from the anchor
  double maxDistanceTime_s = 0.0;  // the first sample at that distance
  double meanX_m = 0.0;            // mean position (arithmetic mean of the samples)
  double meanY_m = 0.0;
  double meanOffset_m = 0.0;     // distance of the mean position from the anchor
  double meanBearing_deg = 0.0;  // of the mean position from the anchor, from +X towards +Y,
                                 // in [0, 360); 0 when the offset is 0 (see below)
  double radius95_m = 0.0;       // about the mean position, holding 95 % of the samples
  int samples = 0;
};

// The watch circle of the track (time_s[i], x_m[i], y_m[i]) about the anchor.
//
// radius95_m is the 95th percentile of the n distances d_i = |(x_i, y_i) - mean| of the
// samples from the mean position, interpolated linearly between order statistics
// (numpy.percentile's default, Hyndman & Fan type 7): with d sorted ascending
// (d_(0) <= ... <= d_(n-1)), h = 0.95 (n - 1), k = floor(h):
//     radius95 = d_(k) + (h - k) (d_(k+1) - d_(k))      (d_(k) itself when k = n - 1).
// So one sample gives 0, and samples all at one distance R from the mean give R.
//
// meanBearing_deg is 0 when the offset is zero or round-off against the track (at most
// 1e-12 of the largest distance from the anchor), where a direction means nothing.
//
// Throws std::invalid_argument when the spans are empty or of different lengths, when a
// time, coordinate or the anchor is not finite, or when the times do not increase strictly.
WatchCircle computeWatchCircle(std::span<const double> time_s, std::span<const double> x_m,
                               std::span<const double> y_m, double anchorX_m, double anchorY_m);

}  // namespace buoysim
