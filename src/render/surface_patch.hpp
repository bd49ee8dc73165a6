// The sea surface sampled each frame on a square grid over the patch around the system: per
// texel the elevation, its two slopes and the slopes' squared length, for the 2-D texture
// every scene shader reads (the water's displacement and per-fragment normals, the
// objects' waterline, the view rays' crossing of the surface). Mipmapped, the last channel
// less the squared mean slope is the variance of the slopes a pixel spans but cannot show
// (as in LEAN mapping): the far sea's roughness. The field is evaluated once per texel;
// the slopes come from central differences of the samples. Texels are about a 12th of the
// dominant wavelength, the side a power of two, so that the mipmaps are box-filtered here
// (llvmpipe's glGenerateMipmap of a float texture costs milliseconds a frame); the patch
// spans several wavelengths and several times the system, so its edge (where the shaders
// fade the waves out) lies far from the system.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "render/surface_field.hpp"
#include "render/system_bounds.hpp"

namespace buoysim {

class SurfacePatch {
 public:
  SurfacePatch(const SurfaceField& field, const SystemBounds& bounds);

  // The texels at time t: texel (i along X, j along Y) at kChannels (j size + i) holds eta
  // (m, up), d eta / dX, d eta / dY and the sum of their squares.
  void sample(double t_s, std::vector<float>& texels) const;
  static constexpr int kChannels = 4;
  // sample's texels as levels[0] and their mip levels, each half the side, down to 1 x 1.
  void sampleMipmapped(double t_s, std::vector<std::vector<float>>& levels) const;
  // The next coarser mip level (side / 2) of `finer` (side `finerSize`, > 1): 2 x 2 means.
  static void downsample(const std::vector<float>& finer, int finerSize, std::vector<float>& coarser);
  // eta at one physics point (X, Y), the field itself.
  double elevation_m(double x_m, double y_m, double t_s) const { return field_.elevation_m(x_m, y_m, t_s); }

  int size() const { return size_; }  // texels per side
  double spacing_m() const { return spacing_m_; }
  // (X, Y) of texel (0, 0)'s centre.
  const Eigen::Vector2d& origin_m() const { return origin_m_; }
  // Texture coordinates of a world point (x, z): uv = (x, z) * uvScale + uvOffset.
  Eigen::Vector2f uvScale() const;
  Eigen::Vector2f uvOffset() const;

  static constexpr int kMinSize = 64;
  static constexpr int kMaxSize = 256;  // 65k field evaluations a frame at the most

 private:
  const SurfaceField& field_;
  int size_ = kMinSize;
  double spacing_m_ = 1.0;
  Eigen::Vector2d origin_m_ = Eigen::Vector2d::Zero();
  mutable std::vector<double> gridScratch_m_;  // the field's grid evaluation, reused every frame
};

}  // namespace buoysim
