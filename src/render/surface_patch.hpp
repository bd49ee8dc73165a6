// The sea surface sampled each frame on a square grid over the patch around the system: per
// texel the elevation of the drawn surface above it, its two slopes and the slopes' squared
// length, for the 2-D texture every scene shader reads (the water's relief and per-fragment
// normals, the objects' waterline, the view rays' crossing of the surface), and the foam
// on it (whitecap_foam.hpp), for a second texture.
//
// The drawn surface is the Lagrangian reading of the field's linear waves
// (lagrangian_surface.hpp), with its mean level put back on the simulation's (its Eulerian
// mean lies meanLevelOffset_m below), and, where a hull cuts the surface, held on the
// simulated elevation there: the offset between the two readings at the hull (second order
// in the waves' steepness: on the storm scene's buoy -0.04 m on average, from -0.46 to +0.06 m
// over 30 minutes) and the waves too short for the grid are added there as a smooth bump
// that vanishes kWaterlineReach wavelengths away, so that the hull's waterline in the
// picture is the timeseries' surface_elevation. A field given only as a callable is
// sampled as it is (no horizontal displacement, no whitecaps).
//
// Mipmapped, the last channel less the squared mean slope is the variance of the slopes a
// pixel spans but cannot show (as in LEAN mapping): the far sea's roughness; the mean
// elevation of a level is the relief a coarse cell of the mesh can carry. The slopes come
// from central differences of the elevations. The texels resolve waves down to an eighth
// of the dominant wavelength (a regular wave: a twelfth of its own), the side a power of two,
// so that the mipmaps are box-filtered here (llvmpipe's glGenerateMipmap of a float texture
// costs milliseconds a frame); the patch spans several wavelengths and several times the
// system, so its edge (where the shaders fade the waves out, patchFade) lies far from it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "render/lagrangian_surface.hpp"
#include "render/surface_field.hpp"
#include "render/system_bounds.hpp"
#include "render/whitecap_foam.hpp"

namespace buoysim {

class SurfacePatch {
 public:
  SurfacePatch(const SurfaceField& field, const SystemBounds& bounds);

  // Where a hull cuts the surface: its axis (physics X, Y) and the simulated eta there.
  struct Waterline {
    double x_m = 0.0, y_m = 0.0, elevation_m = 0.0;
  };
  // The sea at time t: the texels, their mip levels and the foam. Foam remembers the frames
  // before (whitecap_foam.hpp): a first call, or one that goes back in time or jumps ahead,
  // first replays the seconds before t.
  void advance(double t_s, const std::optional<Waterline>& waterline = std::nullopt);

  // advance's texels: level 0 (texel (i along X, j along Y) at kChannels (j size + i): eta
  // (m, up), d eta / dX, d eta / dY and the sum of their squares), then each mip level at
  // half the side down to 1 x 1.
  const std::vector<std::vector<float>>& surfaceLevels() const { return surfaceLevels_; }
  static constexpr int kChannels = 4;
  // The foam's cover of each texel (255 = all foam), with its mip levels likewise.
  const std::vector<std::vector<std::uint8_t>>& foamLevels() const { return foamLevels_; }
  // The next coarser mip level (side / 2) of `finer` (side `finerSize`, > 1): 2 x 2 means.
  template <class Texel>
  static void downsample(const std::vector<Texel>& finer, int finerSize, int channels, std::vector<Texel>& coarser);

  // The drawn surface's elevation at a physics point (X, Y), as the shaders read it
  // (common.glsl surfaceY: bilinear between texel centres, faded towards the patch's edge).
  double drawnElevation_m(double x_m, double y_m) const;
  // eta at one physics point (X, Y), the field itself.
  double elevation_m(double x_m, double y_m, double t_s) const { return field_.elevation_m(x_m, y_m, t_s); }
  // The highest and the lowest drawn elevation of advance's time (0 for a calm sea).
  double highestElevation_m() const { return highest_m_; }
  double lowestElevation_m() const { return lowest_m_; }
  // The steepest slope of advance's texels; whether any of them holds foam.
  double steepestSlope() const { return steepest_; }
  bool foaming() const { return foaming_; }
  // The variance of the slopes of the waves too short for the texels (their roughness).
  double unresolvedSlopeVariance() const { return lagrangian_ ? lagrangian_->unresolvedSlopeVariance() : 0.0; }
  // The mean squared slope of the resolved waves: sum a^2 k^2 / 2.
  double resolvedSlopeVariance() const { return resolvedSlopeVariance_; }

  int size() const { return size_; }  // texels per side
  double spacing_m() const { return spacing_m_; }
  // (X, Y) of texel (0, 0)'s centre.
  const Eigen::Vector2d& origin_m() const { return origin_m_; }
  // Texture coordinates of a world point (x, z): uv = (x, z) * uvScale + uvOffset.
  Eigen::Vector2f uvScale() const;
  Eigen::Vector2f uvOffset() const;

  static constexpr int kMinSize = 64;
  static constexpr int kMaxSize = 256;  // 65k texels of the waves' sums a frame at the most
  // The waterline's bump reaches this many dominant wavelengths from the hull's axis.
  static constexpr double kWaterlineReach = 0.125;

 private:
  void sampleLagrangian(double t_s);
  void sampleField(double t_s);
  void holdWaterline(const Waterline& waterline);
  void finishLevels();
  // The grid's bilinear interpolation of level 0's elevations, without the edge's fade.
  double texelElevation_m(double x_m, double y_m) const;

  const SurfaceField& field_;
  int size_ = kMinSize;
  double spacing_m_ = 1.0;
  Eigen::Vector2d origin_m_ = Eigen::Vector2d::Zero();
  double resolvedSlopeVariance_ = 0.0;
  double highest_m_ = 0.0, lowest_m_ = 0.0, steepest_ = 0.0;
  bool foaming_ = false;
  std::unique_ptr<LagrangianSurface> lagrangian_;  // null: the field has no waves to read
  WhitecapFoam foam_;
  // Per frame, reused.
  LagrangianSamples samples_;
  std::vector<float> jacobians_;
  std::vector<float> elevation_m_;  // level 0's elevations before the slopes
  std::vector<float> foamCover_;
  std::vector<std::vector<float>> surfaceLevels_;
  std::vector<std::vector<std::uint8_t>> foamLevels_;
};

}  // namespace buoysim
