#include "plot/sea_figures.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "analysis/extreme_statistics.hpp"
#include "plot/curve_panel.hpp"
#include "plot/plot_primitives.hpp"

namespace buoysim {

namespace {

constexpr int kFirstSlot = colour_slot::kFamilyFirst;       // blue
constexpr int kSecondSlot = colour_slot::kFamilyFirst + 1;  // orange

CsvTable twoColumns(const char* xName, const char* xUnit, const char* yName, const char* yUnit,
                    const std::vector<double>& x, const std::vector<double>& y) {
  CsvTable table({{xName, xUnit}, {yName, yUnit}});
  for (std::size_t i = 0; i < x.size(); ++i) table.addNumericRow(std::vector<double>{x[i], y[i]});
  return table;
}

AxisRange rangeWithZero(std::span<const double> a, std::span<const double> b) {
  return padded(includeValue(rangeOf({a, b}), 0.0), 0.04);
}

// The upper end of the frequency axis: where the curve's density falls below 0.2 % of its peak for good.
double frequencyExtent_Hz(const std::vector<double>& frequency_Hz, const std::vector<double>& density) {
  if (density.empty()) return 1.0;
  const double peak = *std::max_element(density.begin(), density.end());
  std::size_t last = 0;
  for (std::size_t i = 0; i < density.size(); ++i)
    if (density[i] > 0.002 * peak) last = i;
  return frequency_Hz[std::min(last + 1, frequency_Hz.size() - 1)];
}

}  // namespace

FigureFiles writeWaveSpectrumFigure(const FigureOutput& output, const WaveSpectrumFigure& figure) {
  if (figure.targetFrequency_Hz.size() < 2 || figure.realisedFrequency_Hz.size() < 2)
    throw std::invalid_argument("wave spectrum figure: need target and realised spectra");
  const double fMax_Hz = 1.15 * std::max(frequencyExtent_Hz(figure.targetFrequency_Hz, figure.targetDensity_m2_Hz),
                                         frequencyExtent_Hz(figure.realisedFrequency_Hz, figure.realisedDensity_m2_Hz));
  const Curve curves[] = {
      {fmt::format("Realised at the buoy's mean position (Welch), H_s {:.2f} m", figure.realisedSignificantHeight_m),
       figure.realisedFrequency_Hz, figure.realisedDensity_m2_Hz, kFirstSlot, 0.8},
      {fmt::format("Target, H_s = 4 sqrt(m0) = {:.2f} m", figure.targetSignificantHeight_m), figure.targetFrequency_Hz,
       figure.targetDensity_m2_Hz, kSecondSlot, 1.2, 3}};
  AxesSpec spec;
  spec.title = figure.title;
  spec.xLabel = "Frequency f (Hz)";
  spec.yLabel = "Elevation spectrum S(f) (m²/Hz)";
  spec.x = {0.0, fMax_Hz};
  spec.y = rangeWithZero(figure.realisedDensity_m2_Hz, figure.targetDensity_m2_Hz);
  const NamedTable tables[] = {
      {"", twoColumns("frequency", "Hz", "realised_density", "m^2/Hz", figure.realisedFrequency_Hz,
                      figure.realisedDensity_m2_Hz)},
      {"target", twoColumns("frequency", "Hz", "target_density", "m^2/Hz", figure.targetFrequency_Hz,
                            figure.targetDensity_m2_Hz)}};
  return writeFigure(output, [&](PlotStream& stream) { drawCurvePanel(stream, spec, {}, curves); }, tables);
}

FigureFiles writeTensionSpectrumFigure(const FigureOutput& output, const TensionSpectrumFigure& figure) {
  if (figure.frequency_Hz.size() < 2) throw std::invalid_argument("tension spectrum figure: need a spectrum");
  const double fMax_Hz = 1.15 * frequencyExtent_Hz(figure.frequency_Hz, figure.tensionDensity_kN2_Hz);
  const Curve tension[] = {{"Top tension S_T (Welch)", figure.frequency_Hz, figure.tensionDensity_kN2_Hz, kFirstSlot, 0.8}};
  const Curve response[] = {
      {"Response S_T / S_eta (where S_eta > 1 % of its peak)", figure.responseFrequency_Hz, figure.response_kN2_m2,
       kSecondSlot, 0.8, 1, marker::kCircle}};
  AxesSpec upper;
  upper.title = figure.title;
  upper.yLabel = "S_T (kN²/Hz)";
  upper.xLabel = "Frequency f (Hz)";
  upper.x = {0.0, fMax_Hz};
  upper.y = rangeWithZero(figure.tensionDensity_kN2_Hz, {});
  AxesSpec lower = upper;
  lower.title.clear();
  lower.yLabel = "S_T / S_eta (kN²/m²)";
  lower.y = rangeWithZero(figure.response_kN2_m2, {});
  CsvTable responseTable = twoColumns("frequency", "Hz", "response", "kN^2/m^2", figure.responseFrequency_Hz,
                                      figure.response_kN2_m2);
  const NamedTable tables[] = {
      {"", twoColumns("frequency", "Hz", "tension_density", "kN^2/Hz", figure.frequency_Hz, figure.tensionDensity_kN2_Hz)},
      {"response", std::move(responseTable)}};
  return writeFigure(output,
                     [&](PlotStream& stream) {
                       drawCurvePanel(stream, upper, {0.0, 1.0, 0.5, 1.0}, tension);
                       drawCurvePanel(stream, lower, {0.0, 1.0, 0.0, 0.5}, response);
                     },
                     tables);
}

FigureFiles writeExceedanceFigure(const FigureOutput& output, const ExceedanceFigure& figure) {
  if (figure.peaks_kN.size() < 2) throw std::invalid_argument("exceedance figure: need at least 2 peaks");
  std::vector<double> peaks = figure.peaks_kN;
  std::sort(peaks.begin(), peaks.end(), std::greater<>());
  // The i-th largest of n peaks is exceeded with probability i / (n + 1) (Weibull plotting position).
  Curve measured{fmt::format("Tension peaks between up-crossings ({})", peaks.size()), {}, {}, kFirstSlot, 1.0, 1,
                 marker::kCircle};
  const double n = static_cast<double>(peaks.size());
  CsvTable table({{"peak", "kN"}, {"exceedance_probability", "-"}, {"rayleigh_probability", "-"}});
  for (std::size_t i = 0; i < peaks.size(); ++i) {
    const double probability = static_cast<double>(i + 1) / (n + 1.0);
    measured.x.push_back(peaks[i]);
    measured.y.push_back(std::log10(probability));
    table.addNumericRow(std::vector<double>{peaks[i], probability,
                                            rayleighExceedance(peaks[i], figure.mean_kN, figure.std_kN)});
  }
  const double lowestProbability = 1.0 / (n + 1.0);
  const double decadeFloor = std::floor(std::log10(lowestProbability)) - 0.5;
  Curve rayleigh{fmt::format("Rayleigh: exp(-(T - mean)² / 2σ²), mean {:.2f} kN, σ {:.3f} kN", figure.mean_kN, figure.std_kN),
                 {}, {}, kSecondSlot, 1.2, 3};
  const double xHigh = std::max(peaks.front(), figure.mean_kN + figure.std_kN * std::sqrt(-2.0 * std::log(std::pow(10.0, decadeFloor))));
  for (int i = 0; i <= 200; ++i) {
    const double x = figure.mean_kN + (xHigh - figure.mean_kN) * i / 200.0;
    const double p = rayleighExceedance(x, figure.mean_kN, figure.std_kN);
    if (std::log10(p) < decadeFloor) break;
    rayleigh.x.push_back(x);
    rayleigh.y.push_back(std::log10(p));
  }
  AxesSpec spec;
  spec.title = figure.title;
  spec.xLabel = "Top tension peak T (kN)";
  spec.yLabel = "Probability of exceedance";
  spec.logY = true;
  spec.x = padded(rangeOf({measured.x, rayleigh.x}), 0.03);
  spec.y = {decadeFloor, 0.05};
  const Curve curves[] = {std::move(measured), std::move(rayleigh)};
  const NamedTable tables[] = {{"", std::move(table)}};
  return writeFigure(output, [&](PlotStream& stream) { drawCurvePanel(stream, spec, {}, curves); }, tables);
}

}  // namespace buoysim
