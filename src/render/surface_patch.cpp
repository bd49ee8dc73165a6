#include "render/surface_patch.hpp"

#include <algorithm>
#include <cmath>

namespace buoysim {

namespace {

// Some 12 texels a wavelength (the side is a power of two): bilinear slopes are then
// smooth, and central differences err by (2 pi / 12)^2 / 6 ~ 5 % at the dominant wave.
constexpr double kTexelsPerWavelength = 12.0;
// The patch spans this many dominant wavelengths, and this many times the system's width.
constexpr double kWavelengthsAcross = 6.0;
constexpr double kSystemsAcross = 4.0;
constexpr double kCalmPatch_m = 400.0;

}  // namespace

SurfacePatch::SurfacePatch(const SurfaceField& field, const SystemBounds& bounds) : field_(field) {
  const Eigen::Vector3f box = bounds.size_m();
  const double system_m = std::max({static_cast<double>(box.x()), static_cast<double>(box.z()), 1.0});
  const double wavelength_m = field.dominantWavelength_m;
  double side_m = std::max(kSystemsAcross * system_m, kCalmPatch_m);
  if (wavelength_m > 0.0) side_m = std::max(side_m, kWavelengthsAcross * wavelength_m);
  const double wanted = wavelength_m > 0.0 ? side_m / (wavelength_m / kTexelsPerWavelength) : 0.0;
  // The power of two nearest (in ratio) to the wanted count.
  size_ = kMinSize;
  while (size_ < kMaxSize && wanted > std::sqrt(2.0) * size_) size_ *= 2;
  spacing_m_ = side_m / (size_ - 1);
  const Eigen::Vector3f centre = bounds.centre_m();
  // World x is X, world z is Y.
  origin_m_ = Eigen::Vector2d(centre.x(), centre.z()) - Eigen::Vector2d::Constant(0.5 * side_m);
}

void SurfacePatch::sample(double t_s, std::vector<float>& texels) const {
  const auto n = static_cast<std::size_t>(size_);
  texels.resize(kChannels * n * n);
  const auto eta = [&texels, n](std::size_t i, std::size_t j) { return texels[kChannels * (j * n + i)]; };
  if (field_.elevationGrid_m) {
    gridScratch_m_.resize(n * n);
    field_.elevationGrid_m(origin_m_.x(), spacing_m_, size_, origin_m_.y(), spacing_m_, size_, t_s, gridScratch_m_);
    for (std::size_t k = 0; k < n * n; ++k) texels[kChannels * k] = static_cast<float>(gridScratch_m_[k]);
  } else {
    for (std::size_t j = 0; j < n; ++j) {
      const double y_m = origin_m_.y() + spacing_m_ * static_cast<double>(j);
      for (std::size_t i = 0; i < n; ++i) {
        const double x_m = origin_m_.x() + spacing_m_ * static_cast<double>(i);
        texels[kChannels * (j * n + i)] = static_cast<float>(field_.elevation_m(x_m, y_m, t_s));
      }
    }
  }
  // Central differences inside, one-sided at the edges.
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t j0 = j > 0 ? j - 1 : j, j1 = j + 1 < n ? j + 1 : j;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t i0 = i > 0 ? i - 1 : i, i1 = i + 1 < n ? i + 1 : i;
      float* texel = texels.data() + kChannels * (j * n + i);
      texel[1] = static_cast<float>((eta(i1, j) - eta(i0, j)) / (spacing_m_ * static_cast<double>(i1 - i0)));
      texel[2] = static_cast<float>((eta(i, j1) - eta(i, j0)) / (spacing_m_ * static_cast<double>(j1 - j0)));
      texel[3] = texel[1] * texel[1] + texel[2] * texel[2];
    }
  }
}

void SurfacePatch::sampleMipmapped(double t_s, std::vector<std::vector<float>>& levels) const {
  levels.resize(static_cast<std::size_t>(std::log2(size_)) + 1);
  sample(t_s, levels[0]);
  for (std::size_t level = 1; level < levels.size(); ++level) {
    downsample(levels[level - 1], size_ >> (level - 1), levels[level]);
  }
}

void SurfacePatch::downsample(const std::vector<float>& finer, int finerSize, std::vector<float>& coarser) {
  const auto n = static_cast<std::size_t>(finerSize / 2), fine = static_cast<std::size_t>(finerSize);
  coarser.resize(kChannels * n * n);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      const float* a = finer.data() + kChannels * (2 * j * fine + 2 * i);
      const float* b = a + kChannels * fine;
      for (std::size_t c = 0; c < kChannels; ++c) {
        coarser[kChannels * (j * n + i) + c] = 0.25f * (a[c] + a[c + kChannels] + b[c] + b[c + kChannels]);
      }
    }
  }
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
