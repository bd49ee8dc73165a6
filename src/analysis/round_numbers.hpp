// Round numbers for scale bars, colour-bar ticks and axis limits: the 1, 2, 5 x 10^k series
// (and, for limits, 2.5 x 10^k too) that readers take in at a glance.
#pragma once

namespace buoysim {

// The largest 1, 2 or 5 x 10^k at most `value` (a scale bar that fits); 0 unless value > 0.
double roundNumberAtMost(double value);

// The smallest 1, 2 or 5 x 10^k at least `value` (a tick step); with withTwoAndAHalf also
// 2.5 x 10^k (an axis or colour-bar limit); 0 unless value > 0.
double roundNumberAtLeast(double value, bool withTwoAndAHalf = false);

}  // namespace buoysim
