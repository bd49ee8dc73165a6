// Power spectral density of a sampled signal by Welch's method (MODEL.md "Irregular seas":
// realised elevation against the target spectrum, the top tension's PSD): Hann-windowed
// segments overlapping by half, each transformed with FFTW, their periodograms averaged.
#pragma once

#include <span>
#include <vector>

namespace buoysim {

struct SpectralDensity {
  std::vector<double> frequency_Hz;
  std::vector<double> density;  // one-sided, (signal unit)^2 / Hz: its integral is the variance
  int segments = 0;
};

// The signal's mean is removed first. segmentLength is the number of samples per segment,
// clipped to the signal's length; a signal of fewer than 2 samples gives an empty result.
SpectralDensity welchDensity(std::span<const double> samples, double sampleInterval_s, int segmentLength);

}  // namespace buoysim
