// Wave spectra S(omega) of an irregular sea and the band of frequencies that holds most of
// their energy (MODEL.md "Irregular seas"). Densities are one-sided, in m^2 s/rad, so that
// m0 = integral of S d(omega) is the elevation's variance.
#pragma once

#include <vector>

#include "core/model/model_def.hpp"

namespace buoysim {

// JONSWAP with alpha = 1: S(omega) = g^2 omega^-5 exp(-1.25 (omega_p / omega)^4) gamma^r,
// r = exp(-(omega - omega_p)^2 / (2 sigma^2 omega_p^2)), sigma = 0.07 (omega <= omega_p) or 0.09.
// gamma = 1 is Pierson-Moskowitz. Scaling alpha to a wave height is the discretisation's job.
double jonswapShape_m2_s_rad(double omega_rad_s, double peakOmega_rad_s, double gamma, double gravity_m_s2);

struct FrequencyBand {
  double low_rad_s = 0.0;
  double high_rad_s = 0.0;
};

class WaveSpectrum {
 public:
  // The JONSWAP shape (alpha = 1) of a peak period and peak enhancement.
  static WaveSpectrum jonswap(double peakPeriod_s, double gamma, double gravity_m_s2);
  // A table of S(f) in m^2/Hz, linear between rows and zero outside them.
  static WaveSpectrum table(const SpectrumTableDef& table);

  double density_m2_s_rad(double omega_rad_s) const;
  // m0 over [low, high], by the trapezoidal rule on a fine grid.
  double m0_m2(const FrequencyBand& band) const;
  // The narrowest band whose tails below and above each hold (1 - fraction) / 2 of m0.
  FrequencyBand band(double fraction) const;
  // The frequency of the largest density.
  double peakOmega_rad_s() const;
  // Where S is not zero (the table's rows; JONSWAP up to 20 omega_p, beyond which the
  // omega^-5 tail holds less than 1e-5 of m0).
  const FrequencyBand& support() const { return support_; }

 private:
  WaveSpectrum() = default;
  // Cumulative m0 from the support's low end on a fine grid.
  std::vector<double> cumulativeM0(std::vector<double>& omega_rad_s) const;

  bool tabulated_ = false;
  double peakOmega_rad_s_ = 0.0;
  double gamma_ = 1.0;
  double gravity_m_s2_ = 9.81;
  std::vector<double> omega_rad_s_;   // table rows, as angular frequencies
  std::vector<double> density_m2_s_;  // S(omega) = S(f) / (2 pi)
  FrequencyBand support_;
};

}  // namespace buoysim
