#include "render/surface_patch.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>

namespace buoysim {

namespace {

// A regular wave keeps some 12 texels a wavelength: bilinear slopes are then smooth, and
// central differences err by (2 pi / 12)^2 / 6 ~ 5 %. A sea of many waves resolves its
// shorter ones, down to an eighth of the dominant wavelength at four texels each
// (LagrangianSurface::kSamplesPerWavelength): the crests' relief near the camera.
constexpr double kTexelsPerWavelength = 12.0;
constexpr double kShortestResolved = 1.0 / 8.0;  // of the dominant wavelength
// The patch spans this many dominant wavelengths, and this many times the system's width.
constexpr double kWavelengthsAcross = 6.0;
constexpr double kSystemsAcross = 4.0;
constexpr double kCalmPatch_m = 400.0;

// common.glsl's patchFade: the waves fade out over the patch's outer fifth (texture
// coordinates u, v in [0, 1]).
double patchFade(double u, double v) {
  const double edge = std::min({u, v, 1.0 - u, 1.0 - v});
  const double s = std::clamp(edge / 0.2, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

double shortestWavelength_m(const SurfaceField& field) {
  double kMax_rad_m = 0.0;
  for (const SurfaceWave& wave : field.waves) kMax_rad_m = std::max(kMax_rad_m, std::hypot(wave.kx_rad_m, wave.ky_rad_m));
  return kMax_rad_m > 0.0 ? 2.0 * std::numbers::pi / kMax_rad_m : field.dominantWavelength_m;
}

}  // namespace

template <class Texel>
void SurfacePatch::downsample(const std::vector<Texel>& finer, int finerSize, int channels, std::vector<Texel>& coarser) {
  const auto n = static_cast<std::size_t>(finerSize / 2), fine = static_cast<std::size_t>(finerSize);
  const auto c = static_cast<std::size_t>(channels);
  coarser.resize(c * n * n);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      const Texel* a = finer.data() + c * (2 * j * fine + 2 * i);
      const Texel* b = a + c * fine;
      for (std::size_t k = 0; k < c; ++k) {
        const float sum = static_cast<float>(a[k]) + static_cast<float>(a[k + c]) + static_cast<float>(b[k]) +
                          static_cast<float>(b[k + c]);
        // Bytes round to nearest; floats are exact means.
        if constexpr (std::is_same_v<Texel, std::uint8_t>)
          coarser[c * (j * n + i) + k] = static_cast<std::uint8_t>((static_cast<unsigned>(sum) + 2u) / 4u);
        else
          coarser[c * (j * n + i) + k] = 0.25f * sum;
      }
    }
  }
}

template void SurfacePatch::downsample(const std::vector<float>&, int, int, std::vector<float>&);
template void SurfacePatch::downsample(const std::vector<std::uint8_t>&, int, int, std::vector<std::uint8_t>&);

SurfacePatch::SurfacePatch(const SurfaceField& field, const SystemBounds& bounds) : field_(field) {
  const Eigen::Vector3f box = bounds.size_m();
  const double system_m = std::max({static_cast<double>(box.x()), static_cast<double>(box.z()), 1.0});
  const double wavelength_m = field.dominantWavelength_m;
  double side_m = std::max(kSystemsAcross * system_m, kCalmPatch_m);
  if (wavelength_m > 0.0) side_m = std::max(side_m, kWavelengthsAcross * wavelength_m);
  const double texel_m = std::min(wavelength_m / kTexelsPerWavelength,
                                  std::max(shortestWavelength_m(field), kShortestResolved * wavelength_m) /
                                      LagrangianSurface::kSamplesPerWavelength);
  const double wanted = wavelength_m > 0.0 ? side_m / texel_m : 0.0;
  // The power of two nearest (in ratio) to the wanted count.
  size_ = kMinSize;
  while (size_ < kMaxSize && wanted > std::sqrt(2.0) * size_) size_ *= 2;
  spacing_m_ = side_m / (size_ - 1);
  const Eigen::Vector3f centre = bounds.centre_m();
  // World x is X, world z is Y.
  origin_m_ = Eigen::Vector2d(centre.x(), centre.z()) - Eigen::Vector2d::Constant(0.5 * side_m);
  if (!field.waves.empty()) {
    lagrangian_ = std::make_unique<LagrangianSurface>(field.waves, origin_m_, spacing_m_, size_);
    const double kLimit_rad_m = 2.0 * std::numbers::pi / (LagrangianSurface::kSamplesPerWavelength * spacing_m_);
    for (const SurfaceWave& wave : field.waves) {
      const double k2 = wave.kx_rad_m * wave.kx_rad_m + wave.ky_rad_m * wave.ky_rad_m;
      if (k2 <= kLimit_rad_m * kLimit_rad_m) resolvedSlopeVariance_ += 0.5 * wave.amplitude_m * wave.amplitude_m * k2;
    }
  }
}

void SurfacePatch::sampleLagrangian(double t_s) {
  const auto n = static_cast<std::size_t>(size_);
  const double ramp = field_.rampFactor(t_s);
  // The samples of time t are the foam memory's last (advance's contract).
  foam_.advance(t_s, n * n, [this](double at_s) -> const std::vector<float>& {
    lagrangian_->sample(at_s, field_.rampFactor(at_s), samples_);
    lagrangian_->jacobians(samples_, jacobians_);
    return jacobians_;
  });
  // Each fixed point takes the height and the foam of the particle above it, the mean
  // level put back.
  lagrangian_->atFixedPoints(samples_, foam_.cover(), elevation_m_, foamCover_);
  const auto meanLevel_m = static_cast<float>(ramp * ramp * lagrangian_->meanLevelOffset_m());
  for (float& elevation_m : elevation_m_) elevation_m += meanLevel_m;
}

void SurfacePatch::sampleField(double t_s) {
  const auto n = static_cast<std::size_t>(size_);
  elevation_m_.resize(n * n);
  foamCover_.assign(n * n, 0.0f);
  for (std::size_t j = 0; j < n; ++j) {
    const double y_m = origin_m_.y() + spacing_m_ * static_cast<double>(j);
    for (std::size_t i = 0; i < n; ++i) {
      const double x_m = origin_m_.x() + spacing_m_ * static_cast<double>(i);
      elevation_m_[j * n + i] = static_cast<float>(field_.elevation_m(x_m, y_m, t_s));
    }
  }
}

double SurfacePatch::texelElevation_m(double x_m, double y_m) const {
  const double u = (x_m - origin_m_.x()) / spacing_m_, v = (y_m - origin_m_.y()) / spacing_m_;
  const double last = size_ - 1;
  const double uc = std::clamp(u, 0.0, last), vc = std::clamp(v, 0.0, last);
  const int i0 = std::min(static_cast<int>(uc), size_ - 2), j0 = std::min(static_cast<int>(vc), size_ - 2);
  const double fu = uc - i0, fv = vc - j0;
  const auto n = static_cast<std::size_t>(size_);
  const float* p = elevation_m_.data() + static_cast<std::size_t>(j0) * n + static_cast<std::size_t>(i0);
  return (1.0 - fv) * ((1.0 - fu) * p[0] + fu * p[1]) + fv * ((1.0 - fu) * p[n] + fu * p[n + 1]);
}

double SurfacePatch::drawnElevation_m(double x_m, double y_m) const {
  const Eigen::Vector2f scale = uvScale(), offset = uvOffset();
  return texelElevation_m(x_m, y_m) * patchFade(x_m * scale.x() + offset.x(), y_m * scale.y() + offset.y());
}

void SurfacePatch::holdWaterline(const Waterline& waterline) {
  // A bump w(r) = (1 - (r / R)^2)^2 inside r < R, scaled so that the bilinear elevation at
  // the axis, which the shaders read, becomes the simulated one.
  const double reach_m = std::max(kWaterlineReach * field_.dominantWavelength_m, 2.0 * spacing_m_);
  const auto bump = [&](double x_m, double y_m) {
    const double r2 = ((x_m - waterline.x_m) * (x_m - waterline.x_m) + (y_m - waterline.y_m) * (y_m - waterline.y_m)) /
                      (reach_m * reach_m);
    return r2 < 1.0 ? (1.0 - r2) * (1.0 - r2) : 0.0;
  };
  const double u = (waterline.x_m - origin_m_.x()) / spacing_m_, v = (waterline.y_m - origin_m_.y()) / spacing_m_;
  if (u < 0.0 || v < 0.0 || u > size_ - 1 || v > size_ - 1) return;  // off the patch: the sea is flat there
  // The bump's own bilinear value at the axis, from its texel corners.
  const int i0 = std::min(static_cast<int>(u), size_ - 2), j0 = std::min(static_cast<int>(v), size_ - 2);
  const double fu = u - i0, fv = v - j0;
  const auto at = [&](int i, int j) { return bump(origin_m_.x() + spacing_m_ * i, origin_m_.y() + spacing_m_ * j); };
  const double bumpAtAxis = (1.0 - fv) * ((1.0 - fu) * at(i0, j0) + fu * at(i0 + 1, j0)) +
                            fv * ((1.0 - fu) * at(i0, j0 + 1) + fu * at(i0 + 1, j0 + 1));
  const double offset_m = waterline.elevation_m - texelElevation_m(waterline.x_m, waterline.y_m);
  const int reach = static_cast<int>(std::ceil(reach_m / spacing_m_));
  const auto n = static_cast<std::size_t>(size_);
  for (int j = std::max(0, j0 - reach); j <= std::min(size_ - 1, j0 + 1 + reach); ++j) {
    for (int i = std::max(0, i0 - reach); i <= std::min(size_ - 1, i0 + 1 + reach); ++i) {
      elevation_m_[static_cast<std::size_t>(j) * n + static_cast<std::size_t>(i)] +=
          static_cast<float>(offset_m * at(i, j) / bumpAtAxis);
    }
  }
}

void SurfacePatch::finishLevels() {
  const auto n = static_cast<std::size_t>(size_);
  surfaceLevels_.resize(static_cast<std::size_t>(std::log2(size_)) + 1);
  foamLevels_.resize(surfaceLevels_.size());
  std::vector<float>& texels = surfaceLevels_[0];
  texels.resize(kChannels * n * n);
  foamLevels_[0].resize(n * n);
  // Central differences inside, one-sided at the edges.
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t j0 = j > 0 ? j - 1 : j, j1 = j + 1 < n ? j + 1 : j;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t i0 = i > 0 ? i - 1 : i, i1 = i + 1 < n ? i + 1 : i;
      float* texel = texels.data() + kChannels * (j * n + i);
      texel[0] = elevation_m_[j * n + i];
      texel[1] = static_cast<float>((elevation_m_[j * n + i1] - elevation_m_[j * n + i0]) /
                                    (spacing_m_ * static_cast<double>(i1 - i0)));
      texel[2] = static_cast<float>((elevation_m_[j1 * n + i] - elevation_m_[j0 * n + i]) /
                                    (spacing_m_ * static_cast<double>(j1 - j0)));
      texel[3] = texel[1] * texel[1] + texel[2] * texel[2];
      foamLevels_[0][j * n + i] = static_cast<std::uint8_t>(std::lround(255.0f * std::clamp(foamCover_[j * n + i], 0.0f, 1.0f)));
    }
  }
  float steepest2 = 0.0f;
  for (std::size_t k = 0; k < n * n; ++k) steepest2 = std::max(steepest2, texels[kChannels * k + 3]);
  steepest_ = std::sqrt(steepest2);
  foaming_ = std::any_of(foamLevels_[0].begin(), foamLevels_[0].end(), [](std::uint8_t cover) { return cover > 0; });
  const auto [lowest, highest] = std::minmax_element(elevation_m_.begin(), elevation_m_.end());
  highest_m_ = std::max(0.0f, *highest);
  lowest_m_ = std::min(0.0f, *lowest);
  for (std::size_t level = 1; level < surfaceLevels_.size(); ++level) {
    const int finer = size_ >> (level - 1);
    downsample(surfaceLevels_[level - 1], finer, kChannels, surfaceLevels_[level]);
    downsample(foamLevels_[level - 1], finer, 1, foamLevels_[level]);
  }
}

void SurfacePatch::advance(double t_s, const std::optional<Waterline>& waterline) {
  if (lagrangian_)
    sampleLagrangian(t_s);
  else
    sampleField(t_s);
  if (waterline) holdWaterline(*waterline);
  finishLevels();
}

Eigen::Vector2f SurfacePatch::uvScale() const {
  const auto scale = static_cast<float>(1.0 / (spacing_m_ * size_));
  return {scale, scale};
}

Eigen::Vector2f SurfacePatch::uvOffset() const {
  // Texel centres sit at (k + 0.5) / size.
  const Eigen::Vector2d offset = Eigen::Vector2d::Constant(0.5 / size_) - origin_m_ / (spacing_m_ * size_);
  return offset.cast<float>();
}

}  // namespace buoysim
