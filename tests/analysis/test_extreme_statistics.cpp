// Extreme statistics (MODEL.md "Irregular seas") on synthetic signals with known answers:
// up-crossing period and peaks of a sinusoid, the Rayleigh MPM and exceedance, the Gumbel
// fit by moments, and Welch's density of a sinusoid and of white noise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <random>
#include <vector>

#include "analysis/extreme_statistics.hpp"
#include "analysis/spectral_density.hpp"

namespace buoysim {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<double> sinusoid(double mean, double amplitude, double period_s, double dt_s, double duration_s) {
  std::vector<double> x;
  for (double t = 0.0; t < duration_s; t += dt_s) x.push_back(mean + amplitude * std::sin(2.0 * kPi * t / period_s + 0.3));
  return x;
}

TEST(Upcrossings, ASinusoidCrossesOncePerPeriodWithItsCrestAsPeak) {
  const std::vector<double> x = sinusoid(500.0, 40.0, 8.0, 0.05, 800.0);
  const Upcrossings crossings = meanUpcrossings(x, 0.05);
  EXPECT_EQ(crossings.count, 100);
  EXPECT_NEAR(crossings.meanPeriod_s, 8.0, 1e-3);
  ASSERT_EQ(crossings.peaks.size(), 99u);
  for (double peak : crossings.peaks) EXPECT_NEAR(peak, 540.0, 0.01);
}

TEST(Rayleigh, MostProbableMaximumOfASinusoidsStatistics) {
  const std::vector<double> x = sinusoid(500.0, 40.0, 8.0, 0.05, 800.0);
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  double variance = 0.0;
  for (double v : x) variance += (v - mean) * (v - mean);
  const double sigma = std::sqrt(variance / static_cast<double>(x.size()));
  EXPECT_NEAR(sigma, 40.0 / std::sqrt(2.0), 1e-3);
  const Upcrossings crossings = meanUpcrossings(x, 0.05);
  // 3 h of 8 s waves: 1350 waves, sqrt(2 ln 1350) = 3.7985...
  const double mpm = rayleighMostProbableMaximum(mean, sigma, crossings.meanPeriod_s, 10800.0);
  EXPECT_NEAR(mpm, 500.0 + 40.0 / std::sqrt(2.0) * std::sqrt(2.0 * std::log(1350.0)), 0.01);
  // No waves, or a storm shorter than a wave: the mean.
  EXPECT_EQ(rayleighMostProbableMaximum(500.0, 3.0, 0.0, 10800.0), 500.0);
  EXPECT_EQ(rayleighMostProbableMaximum(500.0, 3.0, 20.0, 10.0), 500.0);
  EXPECT_DOUBLE_EQ(rayleighExceedance(500.0 + 2.0 * 3.0, 500.0, 3.0), std::exp(-2.0));
  EXPECT_EQ(rayleighExceedance(400.0, 500.0, 3.0), 1.0);
}

TEST(Rayleigh, PeaksOfANarrowBandGaussianSeaFollowTheLaw) {
  // A narrow-band Gaussian process: 100 random-phase components in 0.095-0.105 Hz.
  std::mt19937_64 generator(3);
  std::vector<double> omega, phase;
  for (int j = 0; j < 100; ++j) {
    omega.push_back(2.0 * kPi * (0.095 + 0.0001 * (j + static_cast<double>(generator() >> 11) * 0x1.0p-53)));
    phase.push_back(2.0 * kPi * static_cast<double>(generator() >> 11) * 0x1.0p-53);
  }
  std::vector<double> x;
  for (double t = 0.0; t < 40000.0; t += 0.5) {
    double sum = 0.0;
    for (int j = 0; j < 100; ++j) sum += std::cos(omega[j] * t + phase[j]);
    x.push_back(sum * std::sqrt(2.0 / 100.0));  // sigma 1
  }
  const Upcrossings crossings = meanUpcrossings(x, 0.5);
  EXPECT_NEAR(crossings.meanPeriod_s, 10.0, 0.2);
  const double level = 1.5;  // P(peak > 1.5 sigma) = exp(-1.125) = 0.325
  const double fraction =
      static_cast<double>(
          std::count_if(crossings.peaks.begin(), crossings.peaks.end(), [&](double p) { return p > level; })) /
      static_cast<double>(crossings.peaks.size());
  EXPECT_NEAR(fraction, rayleighExceedance(level, 0.0, 1.0), 0.05);
}

TEST(Gumbel, MomentFitRecoversTheDistribution) {
  // Two samples: mean 110, s = 10 sqrt(2) -> beta = s sqrt(6) / pi.
  const std::vector<double> two{100.0, 120.0};
  const GumbelFit exact = fitGumbelByMoments(two);
  const double beta = 10.0 * std::sqrt(2.0) * std::sqrt(6.0) / kPi;
  EXPECT_NEAR(exact.scale, beta, 1e-12);
  EXPECT_NEAR(exact.location, 110.0 - 0.5772156649 * beta, 1e-8);
  EXPECT_NEAR(exact.quantile(0.9), exact.location - beta * std::log(-std::log(0.9)), 1e-12);
  EXPECT_EQ(exact.samples, 2);
  // The quantiles of Gumbel(mu = 200, beta = 15): the fit returns mu and beta.
  std::vector<double> quantiles;
  for (int i = 1; i <= 4000; ++i) quantiles.push_back(200.0 - 15.0 * std::log(-std::log((i - 0.5) / 4000.0)));
  const GumbelFit fit = fitGumbelByMoments(quantiles);
  EXPECT_NEAR(fit.location, 200.0, 0.3);
  EXPECT_NEAR(fit.scale, 15.0, 0.3);
  EXPECT_NEAR(fit.mostProbable(), 200.0, 0.3);
  EXPECT_NEAR(fit.quantile(0.9), 200.0 + 15.0 * 2.2504, 0.6);
  // One seed: no spread.
  const std::vector<double> one{150.0};
  EXPECT_EQ(fitGumbelByMoments(one).scale, 0.0);
  EXPECT_EQ(fitGumbelByMoments(one).location, 150.0);
}

TEST(Welch, DensityIntegratesToTheVarianceAndPeaksAtTheTone) {
  const double dt = 0.25;
  const std::vector<double> x = sinusoid(3.0, 2.0, 10.0, dt, 4096.0);
  const SpectralDensity psd = welchDensity(x, dt, 1024);
  ASSERT_FALSE(psd.density.empty());
  const double df = psd.frequency_Hz[1];
  const double variance = std::accumulate(psd.density.begin(), psd.density.end(), 0.0) * df;
  EXPECT_NEAR(variance, 2.0, 0.02);  // a^2 / 2
  const size_t peak = static_cast<size_t>(std::max_element(psd.density.begin(), psd.density.end()) - psd.density.begin());
  EXPECT_NEAR(psd.frequency_Hz[peak], 0.1, df);
  EXPECT_EQ(psd.segments, 31);
  // White noise of variance 1 sampled at 4 Hz: flat at 2 dt = 0.5 per Hz.
  std::mt19937_64 generator(11);
  std::vector<double> noise;
  for (int i = 0; i < 65536; ++i) {
    double sum = 0.0;
    for (int k = 0; k < 12; ++k) sum += static_cast<double>(generator() >> 11) * 0x1.0p-53;
    noise.push_back(sum - 6.0);  // Irwin-Hall: variance 1
  }
  const SpectralDensity flat = welchDensity(noise, dt, 256);
  const double level = std::accumulate(flat.density.begin() + 1, flat.density.end() - 1, 0.0) / static_cast<double>(flat.density.size() - 2);
  EXPECT_NEAR(level, 2.0 * dt, 0.02);
}

}  // namespace
}  // namespace buoysim
