// The sea's wind ripples at a time, as the water shader reads them: two copies of one tile
// of ripple slopes (rippleSlopes) drifting apart, the second mirrored across the diagonal
// (so that the sum still tiles), added, and coded in RGBA8 with their mip levels. Near the
// eye they give the surface its texture and the glint its glitter; far away the mipmaps
// average them into roughness: the shader takes the variance as the mean squared slope
// less the squared mean (LEAN mapping). Made on the CPU every frame, a fraction of a
// millisecond, so that the shader fetches one texel for both copies (llvmpipe pays for
// every fetch of every fragment), and in 8 bits, which it filters fastest.
// The code, affine so that it averages like the values: a slope s as 0.5 + s / (2 range),
// the squared length of the slope as s^2 / range^2.
#pragma once

#include <cstdint>
#include <vector>

namespace buoysim {

class WindRipples {
 public:
  // size (a power of two) texels a side; their summed slopes' r.m.s. is rmsSlope, clamped to range.
  WindRipples(int size, float rmsSlope, float range);

  // levels[0] (size x size x 4 bytes) and each next level at half the side, down to 1 x 1.
  void at(double t_s, std::vector<std::vector<std::uint8_t>>& levels) const;

  int size() const { return size_; }
  float range() const { return range_; }

 private:
  int size_;
  float range_;
  std::vector<float> tile_;  // two slopes a texel, r.m.s. rmsSlope / sqrt(2)
};

}  // namespace buoysim
