#include "core/sea/wave_components.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>

#include "core/sea/ocean.hpp"
#include "core/sea/uniform_random.hpp"

namespace buoysim {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kBandFraction = 0.995;           // of m0 (MODEL.md "Irregular seas")
constexpr double kRecordAmplitudeFloor = 1.0e-9;  // of the largest record component

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// theta - theta_m from D ~ cos^{2s}(delta / 2) on (-pi, pi], by rejection: delta uniform,
// accepted with probability cos^{2s}(delta / 2) (the density's maximum is 1 at delta = 0).
double spreadOffset_rad(double spreading, UniformRandom& random) {
  if (spreading == 0.0) return 0.0;
  for (;;) {
    const double delta = std::numbers::pi * (2.0 * random.next() - 1.0);
    if (random.next() <= std::pow(std::cos(0.5 * delta), 2.0 * spreading)) return delta;
  }
}

WaveComponent component(double amplitude_m, double omega_rad_s, double direction_rad, double phase_rad,
                        const WaterDef& water) {
  return {amplitude_m, omega_rad_s, solveDispersion(omega_rad_s, water.depth_m, water.gravity_m_s2), direction_rad,
          phase_rad};
}

}  // namespace

double componentsM0_m2(const std::vector<WaveComponent>& components) {
  double m0 = 0.0;
  for (const WaveComponent& c : components) m0 += 0.5 * c.amplitude_m * c.amplitude_m;
  return m0;
}

FrequencyBand componentBand(const WaveSpectrum& spectrum, const WaveDef& waves) {
  FrequencyBand band = spectrum.band(kBandFraction);
  if (waves.frequency_min_Hz > 0.0) band.low_rad_s = kTwoPi * waves.frequency_min_Hz;
  if (waves.frequency_max_Hz > 0.0) band.high_rad_s = kTwoPi * waves.frequency_max_Hz;
  return band;
}

std::vector<WaveComponent> spectrumComponents(const WaveSpectrum& spectrum, const FrequencyBand& band,
                                              double targetM0_m2, const WaveDef& waves, const WaterDef& water) {
  UniformRandom random(static_cast<std::uint64_t>(waves.seed));
  const int count = waves.components;
  const double binWidth_rad_s = (band.high_rad_s - band.low_rad_s) / count;
  const double meanDirection_rad = radians(waves.direction_deg);
  std::vector<WaveComponent> components;
  components.reserve(static_cast<size_t>(count));
  for (int j = 0; j < count; ++j) {
    const double omega_rad_s = band.low_rad_s + (j + random.next()) * binWidth_rad_s;
    const double direction_rad = meanDirection_rad + spreadOffset_rad(waves.spreading, random);
    const double phase_rad = kTwoPi * random.next();
    const double amplitude_m = std::sqrt(2.0 * spectrum.density_m2_s_rad(omega_rad_s) * binWidth_rad_s);
    components.push_back(component(amplitude_m, omega_rad_s, direction_rad, phase_rad, water));
  }
  const double m0_m2 = componentsM0_m2(components);
  const double scale = m0_m2 > 0.0 ? std::sqrt(targetM0_m2 / m0_m2) : 0.0;
  for (WaveComponent& c : components) c.amplitude_m *= scale;
  return components;
}

std::vector<WaveComponent> recordComponents(const ElevationRecordDef& record, const WaveDef& waves,
                                            const WaterDef& water) {
  const int n = static_cast<int>(record.elevation_m.size());
  const double step_s = (record.time_s.back() - record.time_s.front()) / (n - 1);
  const int bins = n / 2 + 1;
  std::vector<double> samples(record.elevation_m);
  std::vector<std::complex<double>> spectrum(static_cast<size_t>(bins));
  // FFTW_ESTIMATE: the plan, and so every bit of the result, does not depend on timings.
  const std::unique_ptr<fftw_plan_s, decltype(&fftw_destroy_plan)> plan(
      fftw_plan_dft_r2c_1d(n, samples.data(), reinterpret_cast<fftw_complex*>(spectrum.data()), FFTW_ESTIMATE),
      &fftw_destroy_plan);
  fftw_execute(plan.get());

  std::vector<double> amplitude_m(static_cast<size_t>(bins), 0.0);
  for (int m = 1; m < bins; ++m) {
    const bool nyquist = 2 * m == n;
    amplitude_m[m] = (nyquist ? 1.0 : 2.0) * std::abs(spectrum[m]) / n;
  }
  // The band holding 99.5 % of the record's m0, unless the scene gives its ends.
  std::vector<double> cumulative(static_cast<size_t>(bins), 0.0);
  for (int m = 1; m < bins; ++m) cumulative[m] = cumulative[m - 1] + 0.5 * amplitude_m[m] * amplitude_m[m];
  const double tail = 0.5 * (1.0 - kBandFraction) * cumulative.back();
  const double resolution_rad_s = kTwoPi / (n * step_s);
  int first = 1, last = bins - 1;
  while (first < last && cumulative[first] <= tail) ++first;
  while (last > first && cumulative[last - 1] >= cumulative.back() - tail) --last;
  const double low_rad_s = waves.frequency_min_Hz > 0.0 ? kTwoPi * waves.frequency_min_Hz : first * resolution_rad_s;
  const double high_rad_s = waves.frequency_max_Hz > 0.0 ? kTwoPi * waves.frequency_max_Hz : last * resolution_rad_s;

  const double largest_m = *std::max_element(amplitude_m.begin(), amplitude_m.end());
  std::vector<WaveComponent> components;
  for (int m = 1; m < bins; ++m) {
    const double omega_rad_s = m * resolution_rad_s;
    if (omega_rad_s < low_rad_s || omega_rad_s > high_rad_s) continue;
    if (!(amplitude_m[m] > kRecordAmplitudeFloor * largest_m)) continue;
    components.push_back(
        component(amplitude_m[m], omega_rad_s, radians(waves.direction_deg), -std::arg(spectrum[m]), water));
  }
  return components;
}

std::vector<WaveComponent> seaComponents(const WaveDef& waves, const WaterDef& water) {
  switch (waves.type) {
    case WaveType::Jonswap: {
      const WaveSpectrum spectrum = WaveSpectrum::jonswap(waves.period_s, waves.peak_enhancement, water.gravity_m_s2);
      const double m0_m2 = std::pow(waves.height_m / 4.0, 2);  // H_s = 4 sqrt(m0)
      return spectrumComponents(spectrum, componentBand(spectrum, waves), m0_m2, waves, water);
    }
    case WaveType::Spectrum: {
      const WaveSpectrum spectrum = WaveSpectrum::table(waves.spectrum);
      const FrequencyBand band = componentBand(spectrum, waves);
      return spectrumComponents(spectrum, band, spectrum.m0_m2(band), waves, water);
    }
    case WaveType::Record: return recordComponents(waves.record, waves, water);
    case WaveType::None:
    case WaveType::Airy: break;
  }
  return {};
}

}  // namespace buoysim
