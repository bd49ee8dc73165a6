#include "render/lagrangian_surface.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/sea/simd/instruction_clones.hpp"

namespace buoysim {

namespace {

// One row of labels, kBlock waves w: with A_w = a cos(rho), B_w = a sin(rho) of the row's
// phase rho, a cos(psi) = A cos(kx X) - B sin(kx X) and a sin(psi) = A sin(kx X) + B cos(kx X),
// added to the row's sums with the waves' weights: eta, and xi along X and Y. Several waves
// a pass keep the row's sums in registers.
constexpr int kBlock = 4;
struct WaveBlock {
  const float* cosX[kBlock];
  const float* sinX[kBlock];
  float a[kBlock], b[kBlock];
  float weightX[kBlock], weightY[kBlock];
};

template <int kWaves>
BUOYSIM_CLONES void accumulateRow(int n, const WaveBlock& block, float* __restrict eta, float* __restrict xiX,
                                  float* __restrict xiY) {
  BUOYSIM_INDEPENDENT_ITERATIONS
  for (int i = 0; i < n; ++i) {
    float sumEta = 0.0f, sumX = 0.0f, sumY = 0.0f;
    for (int w = 0; w < kWaves; ++w) {
      const float cosX = block.cosX[w][i], sinX = block.sinX[w][i];
      const float s = block.a[w] * sinX + block.b[w] * cosX;
      sumEta += block.a[w] * cosX - block.b[w] * sinX;
      sumX += block.weightX[w] * s;
      sumY += block.weightY[w] * s;
    }
    eta[i] += sumEta;
    xiX[i] += sumX;
    xiY[i] += sumY;
  }
}

void accumulateRowBlock(int n, int waves, const WaveBlock& block, float* eta, float* xiX, float* xiY) {
  switch (waves) {
    case 1: return accumulateRow<1>(n, block, eta, xiX, xiY);
    case 2: return accumulateRow<2>(n, block, eta, xiX, xiY);
    case 3: return accumulateRow<3>(n, block, eta, xiX, xiY);
    default: return accumulateRow<kBlock>(n, block, eta, xiX, xiY);
  }
}

}  // namespace

LagrangianSurface::LagrangianSurface(std::span<const SurfaceWave> waves, const Eigen::Vector2d& origin_m,
                                     double spacing_m, int size)
    : size_(size), spacing_m_(spacing_m), origin_m_(origin_m) {
  const double kLimit_rad_m = 2.0 * std::numbers::pi / (kSamplesPerWavelength * spacing_m);
  const auto n = static_cast<std::size_t>(size);
  for (const SurfaceWave& wave : waves) {
    const double k = std::hypot(wave.kx_rad_m, wave.ky_rad_m);
    if (wave.amplitude_m == 0.0 || k == 0.0) continue;
    if (k > kLimit_rad_m) {
      unresolvedSlopeVariance_ += 0.5 * wave.amplitude_m * wave.amplitude_m * k * k;
      continue;
    }
    amplitude_m_.push_back(wave.amplitude_m);
    omega_rad_s_.push_back(wave.omega_rad_s);
    phase_rad_.push_back(wave.phase_rad);
    // xi = -a coth(kh) (k / |k|) sin(psi).
    const double ux = wave.kx_rad_m / k, uy = wave.ky_rad_m / k, h = wave.horizontal;
    xiXWeight_.push_back(static_cast<float>(-h * ux));
    xiYWeight_.push_back(static_cast<float>(-h * uy));
    meanLevelOffset_m_ += 0.5 * k * wave.amplitude_m * wave.amplitude_m * h;
    for (std::size_t i = 0; i < n; ++i) {
      const double x_m = origin_m.x() + spacing_m * static_cast<double>(i);
      const double y_m = origin_m.y() + spacing_m * static_cast<double>(i);
      columnCos_.push_back(static_cast<float>(std::cos(wave.kx_rad_m * x_m)));
      columnSin_.push_back(static_cast<float>(std::sin(wave.kx_rad_m * x_m)));
      rowCos_.push_back(static_cast<float>(std::cos(wave.ky_rad_m * y_m)));
      rowSin_.push_back(static_cast<float>(std::sin(wave.ky_rad_m * y_m)));
    }
  }
}

void LagrangianSurface::sample(double t_s, double ramp, LagrangianSamples& out) const {
  const auto n = static_cast<std::size_t>(size_), waves = amplitude_m_.size();
  for (auto* field : {&out.eta_m, &out.xiX_m, &out.xiY_m}) field->assign(n * n, 0.0f);
  // Each wave's row phases turned by its time phase phi - omega t: A, B per (wave, row).
  rowA_.resize(waves * n);
  rowB_.resize(waves * n);
  for (std::size_t w = 0; w < waves; ++w) {
    const double time_rad = phase_rad_[w] - omega_rad_s_[w] * t_s;
    const double a = ramp * amplitude_m_[w], c = a * std::cos(time_rad), s = a * std::sin(time_rad);
    for (std::size_t j = 0; j < n; ++j) {
      const double rowCos = rowCos_[w * n + j], rowSin = rowSin_[w * n + j];
      rowA_[w * n + j] = static_cast<float>(rowCos * c - rowSin * s);
      rowB_[w * n + j] = static_cast<float>(rowSin * c + rowCos * s);
    }
  }
  WaveBlock block{};
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t start = j * n;
    for (std::size_t first = 0; first < waves; first += kBlock) {
      const int count = static_cast<int>(std::min<std::size_t>(kBlock, waves - first));
      for (int b = 0; b < count; ++b) {
        const std::size_t w = first + static_cast<std::size_t>(b);
        block.cosX[b] = columnCos_.data() + w * n;
        block.sinX[b] = columnSin_.data() + w * n;
        block.a[b] = rowA_[w * n + j];
        block.b[b] = rowB_[w * n + j];
        block.weightX[b] = xiXWeight_[w];
        block.weightY[b] = xiYWeight_[w];
      }
      accumulateRowBlock(size_, count, block, out.eta_m.data() + start, out.xiX_m.data() + start,
                         out.xiY_m.data() + start);
    }
  }
}

void LagrangianSurface::jacobians(const LagrangianSamples& samples, std::vector<float>& out) const {
  const auto n = static_cast<std::size_t>(size_);
  out.resize(n * n);
  const float *xiX = samples.xiX_m.data(), *xiY = samples.xiY_m.data();
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t j0 = j > 0 ? j - 1 : j, j1 = j + 1 < n ? j + 1 : j;
    const auto dy = static_cast<float>(spacing_m_ * static_cast<double>(j1 - j0));
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t i0 = i > 0 ? i - 1 : i, i1 = i + 1 < n ? i + 1 : i;
      const auto dx = static_cast<float>(spacing_m_ * static_cast<double>(i1 - i0));
      const float xx = (xiX[j * n + i1] - xiX[j * n + i0]) / dx, xy = (xiX[j1 * n + i] - xiX[j0 * n + i]) / dy;
      const float yx = (xiY[j * n + i1] - xiY[j * n + i0]) / dx, yy = (xiY[j1 * n + i] - xiY[j0 * n + i]) / dy;
      out[j * n + i] = (1.0f + xx) * (1.0f + yy) - xy * yx;
    }
  }
}

void LagrangianSurface::atFixedPoints(const LagrangianSamples& samples, const std::vector<float>& carried,
                                      std::vector<float>& eta_m, std::vector<float>& carriedOut) const {
  const auto n = static_cast<std::size_t>(size_);
  eta_m.resize(n * n);
  carriedOut.resize(n * n);
  const auto toGrid = static_cast<float>(1.0 / spacing_m_);
  const float last = static_cast<float>(size_ - 1);
  const float *xiX = samples.xiX_m.data(), *xiY = samples.xiY_m.data();
  // The four labels round grid coordinates (u, v), clamped to the grid, and their weights.
  struct Corners {
    std::size_t p;
    float w00, w10, w01, w11;
  };
  const auto corners = [&](float u, float v) {
    const float uc = std::clamp(u, 0.0f, last), vc = std::clamp(v, 0.0f, last);
    const int i0 = std::min(static_cast<int>(uc), size_ - 2), j0 = std::min(static_cast<int>(vc), size_ - 2);
    const float fu = uc - static_cast<float>(i0), fv = vc - static_cast<float>(j0);
    return Corners{static_cast<std::size_t>(j0) * n + static_cast<std::size_t>(i0), (1.0f - fu) * (1.0f - fv),
                   fu * (1.0f - fv), (1.0f - fu) * fv, fu * fv};
  };
  const auto at = [n](const float* field, const Corners& c) {
    return c.w00 * field[c.p] + c.w10 * field[c.p + 1] + c.w01 * field[c.p + n] + c.w11 * field[c.p + n + 1];
  };
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = j * n + i;
      const auto x = static_cast<float>(i), y = static_cast<float>(j);
      // The first step reads xi at the point itself; each next one at the last label found.
      float u = x - toGrid * xiX[k], v = y - toGrid * xiY[k];
      for (int step = 1; step < kInversionSteps; ++step) {
        const Corners c = corners(u, v);
        u = x - toGrid * at(xiX, c);
        v = y - toGrid * at(xiY, c);
      }
      const Corners c = corners(u, v);
      eta_m[k] = at(samples.eta_m.data(), c);
      carriedOut[k] = at(carried.data(), c);
    }
  }
}

}  // namespace buoysim
