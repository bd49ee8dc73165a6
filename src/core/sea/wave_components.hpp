// The linear Airy components j of an irregular sea, eta = sum a_j cos(psi_j) with
// psi_j = k_j (X cos theta_j + Y sin theta_j) - omega_j t + phi_j (MODEL.md "Irregular seas"),
// made from a spectrum with seeded random draws or from a measured record by FFT.
#pragma once

#include <vector>

#include "core/model/model_def.hpp"
#include "core/sea/wave_spectrum.hpp"

namespace buoysim {

struct WaveComponent {
  double amplitude_m = 0.0;      // a_j
  double omega_rad_s = 0.0;      // omega_j
  double k_rad_m = 0.0;          // k_j from omega_j^2 = g k tanh(k h)
  double direction_rad = 0.0;    // theta_j, where it travels to
  double phase_rad = 0.0;        // phi_j
};

// The band the components span: the scene's frequency_min_Hz / frequency_max_Hz, each 0
// taken from the spectrum's band holding 99.5 % of m0.
FrequencyBand componentBand(const WaveSpectrum& spectrum, const WaveDef& waves);

// N components over the band in bins of equal width: omega_j uniform in its own bin,
// a_j = sqrt(2 S(omega_j) d omega) scaled so that sum a_j^2 / 2 = targetM0_m2 exactly,
// theta_j from D(theta) ~ cos^{2s}((theta - theta_m) / 2) (s = 0: theta_m), phi_j uniform
// in [0, 2 pi). Draws per component in that order, from mt19937_64(seed).
std::vector<WaveComponent> spectrumComponents(const WaveSpectrum& spectrum, const FrequencyBand& band,
                                              double targetM0_m2, const WaveDef& waves, const WaterDef& water);

// A record eta(t_n), n < N, at X = Y = 0 decomposed by a real FFT (FFTW): component m has
// omega_m = 2 pi m / (N dt), a_m = 2 |X_m| / N (|X_{N/2}| / N at Nyquist) and phi_m = -arg X_m,
// so that the sum reproduces the record at its sample times (t = 0 at the first sample) and
// repeats it with period N dt. The mean is left out; so are components outside the band
// (frequency_min_Hz / frequency_max_Hz; 0 = the band holding 99.5 % of the record's m0) and
// those below 1e-9 of the largest amplitude (the transform's round-off). Long-crested.
std::vector<WaveComponent> recordComponents(const ElevationRecordDef& record, const WaveDef& waves,
                                            const WaterDef& water);

// The components of an irregular sea def (jonswap, spectrum, record).
std::vector<WaveComponent> seaComponents(const WaveDef& waves, const WaterDef& water);

// m0 = sum a_j^2 / 2.
double componentsM0_m2(const std::vector<WaveComponent>& components);

}  // namespace buoysim
