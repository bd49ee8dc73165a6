// The figures of a run in an irregular sea (MODEL.md "Irregular seas"), each as PNG + SVG
// with its data as CSV:
//   wave_spectrum     target S(f) against the one realised at the buoy's mean position (Welch)
//   tension_spectrum  the top tension's PSD, and the response S_T / S_eta where the sea has energy
//   exceedance        the probability that a tension peak exceeds a level, against the Rayleigh law (decades)
#pragma once

#include <string>
#include <vector>

#include "plot/figure_writer.hpp"

namespace buoysim {

struct WaveSpectrumFigure {
  std::string title;
  std::vector<double> targetFrequency_Hz, targetDensity_m2_Hz;
  std::vector<double> realisedFrequency_Hz, realisedDensity_m2_Hz;
  double targetSignificantHeight_m = 0.0;    // 4 sqrt(m0) of the components
  double realisedSignificantHeight_m = 0.0;  // of the realised elevation
};
FigureFiles writeWaveSpectrumFigure(const FigureOutput& output, const WaveSpectrumFigure& figure);

struct TensionSpectrumFigure {
  std::string title;
  std::vector<double> frequency_Hz;
  std::vector<double> tensionDensity_kN2_Hz;  // S_T
  std::vector<double> responseFrequency_Hz;   // where S_eta holds energy
  std::vector<double> response_kN2_m2;        // S_T / S_eta
};
FigureFiles writeTensionSpectrumFigure(const FigureOutput& output, const TensionSpectrumFigure& figure);

struct ExceedanceFigure {
  std::string title;
  std::vector<double> peaks_kN;  // the tension peaks between mean up-crossings
  double mean_kN = 0.0;
  double std_kN = 0.0;
};
FigureFiles writeExceedanceFigure(const FigureOutput& output, const ExceedanceFigure& figure);

}  // namespace buoysim
