#include "core/sea/wave_spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace buoysim {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Grid of the numerical integrals: fine enough that m0 and the band's ends are exact to
// well below the 0.5 % of m0 left out of the band.
constexpr int kIntegrationIntervals = 20000;
constexpr double kJonswapSupportPeaks = 20.0;
}  // namespace

// MODEL.md "Irregular seas": JONSWAP.
double jonswapShape_m2_s_rad(double omega_rad_s, double peakOmega_rad_s, double gamma, double gravity_m_s2) {
  if (omega_rad_s <= 0.0) return 0.0;
  const double ratio = peakOmega_rad_s / omega_rad_s;
  const double sigma = omega_rad_s <= peakOmega_rad_s ? 0.07 : 0.09;
  const double offset = (omega_rad_s - peakOmega_rad_s) / (sigma * peakOmega_rad_s);
  const double r = std::exp(-0.5 * offset * offset);
  const double omega2 = omega_rad_s * omega_rad_s;
  return gravity_m_s2 * gravity_m_s2 / (omega2 * omega2 * omega_rad_s) * std::exp(-1.25 * std::pow(ratio, 4)) *
         std::pow(gamma, r);
}

WaveSpectrum WaveSpectrum::jonswap(double peakPeriod_s, double gamma, double gravity_m_s2) {
  WaveSpectrum spectrum;
  spectrum.peakOmega_rad_s_ = kTwoPi / peakPeriod_s;
  spectrum.gamma_ = gamma;
  spectrum.gravity_m_s2_ = gravity_m_s2;
  spectrum.support_ = {0.0, kJonswapSupportPeaks * spectrum.peakOmega_rad_s_};
  return spectrum;
}

WaveSpectrum WaveSpectrum::table(const SpectrumTableDef& table) {
  WaveSpectrum spectrum;
  spectrum.tabulated_ = true;
  for (size_t row = 0; row < table.frequency_Hz.size(); ++row) {
    spectrum.omega_rad_s_.push_back(kTwoPi * table.frequency_Hz[row]);
    spectrum.density_m2_s_.push_back(table.density_m2_Hz[row] / kTwoPi);
  }
  spectrum.support_ = {spectrum.omega_rad_s_.front(), spectrum.omega_rad_s_.back()};
  const auto peak = std::max_element(spectrum.density_m2_s_.begin(), spectrum.density_m2_s_.end());
  spectrum.peakOmega_rad_s_ = spectrum.omega_rad_s_[static_cast<size_t>(peak - spectrum.density_m2_s_.begin())];
  return spectrum;
}

double WaveSpectrum::density_m2_s_rad(double omega_rad_s) const {
  if (!tabulated_) return jonswapShape_m2_s_rad(omega_rad_s, peakOmega_rad_s_, gamma_, gravity_m_s2_);
  if (!(omega_rad_s >= omega_rad_s_.front() && omega_rad_s <= omega_rad_s_.back())) return 0.0;
  const auto upper = std::upper_bound(omega_rad_s_.begin(), omega_rad_s_.end(), omega_rad_s);
  if (upper == omega_rad_s_.end()) return density_m2_s_.back();
  const size_t i = static_cast<size_t>(upper - omega_rad_s_.begin());
  const double w = (omega_rad_s - omega_rad_s_[i - 1]) / (omega_rad_s_[i] - omega_rad_s_[i - 1]);
  return (1.0 - w) * density_m2_s_[i - 1] + w * density_m2_s_[i];
}

double WaveSpectrum::m0_m2(const FrequencyBand& band) const {
  const double step = (band.high_rad_s - band.low_rad_s) / kIntegrationIntervals;
  double sum = 0.5 * (density_m2_s_rad(band.low_rad_s) + density_m2_s_rad(band.high_rad_s));
  for (int i = 1; i < kIntegrationIntervals; ++i) sum += density_m2_s_rad(band.low_rad_s + i * step);
  return sum * step;
}

std::vector<double> WaveSpectrum::cumulativeM0(std::vector<double>& omega_rad_s) const {
  const double step = (support_.high_rad_s - support_.low_rad_s) / kIntegrationIntervals;
  omega_rad_s.resize(kIntegrationIntervals + 1);
  std::vector<double> cumulative(kIntegrationIntervals + 1, 0.0);
  double previous = density_m2_s_rad(support_.low_rad_s);
  omega_rad_s[0] = support_.low_rad_s;
  for (int i = 1; i <= kIntegrationIntervals; ++i) {
    omega_rad_s[i] = support_.low_rad_s + i * step;
    const double density = density_m2_s_rad(omega_rad_s[i]);
    cumulative[i] = cumulative[i - 1] + 0.5 * (previous + density) * step;
    previous = density;
  }
  return cumulative;
}

FrequencyBand WaveSpectrum::band(double fraction) const {
  std::vector<double> omega;
  const std::vector<double> cumulative = cumulativeM0(omega);
  const double total = cumulative.back();
  const double tail = 0.5 * (1.0 - fraction) * total;
  // The grid point at or below the lower quantile and at or above the upper one, so the
  // band holds at least `fraction`.
  const auto low = std::upper_bound(cumulative.begin(), cumulative.end(), tail);
  const auto high = std::lower_bound(cumulative.begin(), cumulative.end(), total - tail);
  const size_t lowIndex = low == cumulative.begin() ? 0 : static_cast<size_t>(low - cumulative.begin()) - 1;
  const size_t highIndex = std::min(static_cast<size_t>(high - cumulative.begin()), omega.size() - 1);
  return {omega[lowIndex], omega[highIndex]};
}

double WaveSpectrum::peakOmega_rad_s() const { return peakOmega_rad_s_; }

}  // namespace buoysim
