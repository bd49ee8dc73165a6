#include "study/sea_run_figures.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include <fmt/format.h>

#include "analysis/extreme_statistics.hpp"
#include "analysis/spectral_density.hpp"
#include "core/sea/wave_components.hpp"
#include "core/sea/wave_spectrum.hpp"
#include "plot/sea_figures.hpp"
#include "plot/units.hpp"

namespace buoysim::study {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr int kTargetPoints = 400;
constexpr double kResponseFloor = 0.01;  // of the elevation spectrum's peak

// Welch segments: a power of two holding about a quarter of the window (>= 7 segments
// overlapping by half: resolution against variance), between 64 and 8192 samples.
int segmentLength(std::size_t samples) {
  int length = 64;
  while (length < 8192 && static_cast<std::size_t>(2 * length) * 4 <= samples) length *= 2;
  return length;
}

double variance(const std::vector<double>& x) {
  if (x.empty()) return 0.0;
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  double sum = 0.0;
  for (double v : x) sum += (v - mean) * (v - mean);
  return sum / static_cast<double>(x.size());
}

// The spectrum the components were drawn from, S(f) in m^2/Hz, with the amplitudes' scaling
// (JONSWAP's alpha, a table's band); a record's own Welch density.
void targetSpectrum(const WaveDef& waves, const WaterDef& water, WaveSpectrumFigure& figure) {
  if (waves.type == WaveType::Record) {
    const ElevationRecordDef& record = waves.record;
    const double step_s = (record.time_s.back() - record.time_s.front()) / static_cast<double>(record.time_s.size() - 1);
    const SpectralDensity density = welchDensity(record.elevation_m, step_s, segmentLength(record.elevation_m.size()));
    figure.targetFrequency_Hz = density.frequency_Hz;
    figure.targetDensity_m2_Hz = density.density;
    return;
  }
  const WaveSpectrum spectrum = waves.type == WaveType::Jonswap
                                    ? WaveSpectrum::jonswap(waves.period_s, waves.peak_enhancement, water.gravity_m_s2)
                                    : WaveSpectrum::table(waves.spectrum);
  const FrequencyBand band = componentBand(spectrum, waves);
  const double targetM0_m2 =
      waves.type == WaveType::Jonswap ? std::pow(waves.height_m / 4.0, 2) : spectrum.m0_m2(band);
  const double shapeM0_m2 = spectrum.m0_m2(band);
  const double scale = shapeM0_m2 > 0.0 ? targetM0_m2 / shapeM0_m2 : 0.0;
  for (int i = 0; i <= kTargetPoints; ++i) {
    const double omega = band.low_rad_s + (band.high_rad_s - band.low_rad_s) * i / kTargetPoints;
    figure.targetFrequency_Hz.push_back(omega / kTwoPi);
    figure.targetDensity_m2_Hz.push_back(kTwoPi * scale * spectrum.density_m2_s_rad(omega));  // S(f) = 2 pi S(omega)
  }
}

}  // namespace

std::vector<std::filesystem::path> writeSeaFigures(const SceneDef& scene, const Model& model,
                                                   const RunAnalysis& analysis, const std::filesystem::path& directory,
                                                   const std::string& conditions) {
  const IrregularSea* sea = model.ocean.irregularSea();
  if (sea == nullptr) return {};
  const AnalysisWindow& window = analysis.window();
  const std::vector<double>& time_s = analysis.time_s();
  const std::vector<double> meanX_m = analysis.meanNodeX_m(), meanY_m = analysis.meanNodeY_m();
  std::vector<double> elevation_m, tension_kN;
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    if (!window.statistics().contains(time_s[i])) continue;
    elevation_m.push_back(model.ocean.elevation_m(meanX_m.front(), meanY_m.front(), time_s[i]));
    tension_kN.push_back(kilonewtonsFromNewtons(analysis.topTension_N()[i]));
  }
  std::vector<std::filesystem::path> images;
  if (tension_kN.size() < 64) return images;
  const double dt_s = scene.simulation.output_dt_s;
  const int length = segmentLength(tension_kN.size());

  WaveSpectrumFigure wave;
  wave.title = fmt::format("Wave spectrum at the buoy's mean position, {}", conditions);
  targetSpectrum(scene.model.waves, scene.model.water, wave);
  const SpectralDensity realised = welchDensity(elevation_m, dt_s, length);
  wave.realisedFrequency_Hz = realised.frequency_Hz;
  wave.realisedDensity_m2_Hz = realised.density;
  wave.targetSignificantHeight_m = sea->significantHeight_m();
  wave.realisedSignificantHeight_m = 4.0 * std::sqrt(variance(elevation_m));
  const FigureFiles waveFiles = writeWaveSpectrumFigure({directory, "wave_spectrum", {}}, wave);
  images.insert(images.end(), waveFiles.images.begin(), waveFiles.images.end());

  TensionSpectrumFigure tension;
  tension.title = fmt::format("Top tension spectrum and response, {}", conditions);
  const SpectralDensity tensionDensity = welchDensity(tension_kN, dt_s, length);
  tension.frequency_Hz = tensionDensity.frequency_Hz;
  tension.tensionDensity_kN2_Hz = tensionDensity.density;
  const double etaPeak = *std::max_element(realised.density.begin(), realised.density.end());
  for (std::size_t k = 0; k < realised.density.size(); ++k) {
    if (!(realised.density[k] > kResponseFloor * etaPeak)) continue;
    tension.responseFrequency_Hz.push_back(realised.frequency_Hz[k]);
    tension.response_kN2_m2.push_back(tensionDensity.density[k] / realised.density[k]);
  }
  const FigureFiles tensionFiles = writeTensionSpectrumFigure({directory, "tension_spectrum", {}}, tension);
  images.insert(images.end(), tensionFiles.images.begin(), tensionFiles.images.end());

  ExceedanceFigure exceedance;
  exceedance.title = fmt::format("Top tension peaks against the Rayleigh law, {}", conditions);
  exceedance.peaks_kN = meanUpcrossings(tension_kN, dt_s).peaks;
  exceedance.mean_kN = std::accumulate(tension_kN.begin(), tension_kN.end(), 0.0) / static_cast<double>(tension_kN.size());
  exceedance.std_kN = std::sqrt(variance(tension_kN));
  if (exceedance.peaks_kN.size() >= 2) {
    const FigureFiles files = writeExceedanceFigure({directory, "exceedance", {}}, exceedance);
    images.insert(images.end(), files.images.begin(), files.images.end());
  }
  return images;
}

}  // namespace buoysim::study
