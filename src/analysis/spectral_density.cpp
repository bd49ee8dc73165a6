#include "analysis/spectral_density.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <numeric>

namespace buoysim {

SpectralDensity welchDensity(std::span<const double> samples, double sampleInterval_s, int segmentLength) {
  SpectralDensity result;
  const int n = static_cast<int>(samples.size());
  const int length = std::min(segmentLength, n);
  if (length < 2) return result;
  const double mean = std::accumulate(samples.begin(), samples.end(), 0.0) / n;
  const int bins = length / 2 + 1;
  std::vector<double> window(static_cast<size_t>(length)), segment(static_cast<size_t>(length));
  double windowPower = 0.0;
  for (int i = 0; i < length; ++i) {
    window[i] = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * i / length));  // periodic Hann
    windowPower += window[i] * window[i];
  }
  std::vector<std::complex<double>> transform(static_cast<size_t>(bins));
  // FFTW_ESTIMATE: the same plan, and so the same bits, on every run.
  const std::unique_ptr<fftw_plan_s, decltype(&fftw_destroy_plan)> plan(
      fftw_plan_dft_r2c_1d(length, segment.data(), reinterpret_cast<fftw_complex*>(transform.data()), FFTW_ESTIMATE),
      &fftw_destroy_plan);
  result.density.assign(static_cast<size_t>(bins), 0.0);
  const int hop = std::max(1, length / 2);
  for (int start = 0; start + length <= n; start += hop) {
    for (int i = 0; i < length; ++i) segment[i] = (samples[static_cast<size_t>(start + i)] - mean) * window[i];
    fftw_execute(plan.get());
    for (int k = 0; k < bins; ++k) {
      const bool edge = k == 0 || 2 * k == length;  // DC and Nyquist are not folded
      result.density[k] += (edge ? 1.0 : 2.0) * std::norm(transform[k]);
    }
    ++result.segments;
  }
  const double scale = sampleInterval_s / (windowPower * result.segments);
  result.frequency_Hz.resize(static_cast<size_t>(bins));
  for (int k = 0; k < bins; ++k) {
    result.density[k] *= scale;
    result.frequency_Hz[k] = k / (length * sampleInterval_s);
  }
  return result;
}

}  // namespace buoysim
