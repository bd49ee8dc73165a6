// Plausible, deterministic stand-ins for simulation output, so the figure tests do not
// depend on the simulation core. Shapes only resemble a moored buoy; they are not physics.
#pragma once

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "plot/figure_writer.hpp"
#include "analysis/profile_envelope.hpp"

namespace buoysim::test {

inline constexpr double kDepth_m = 60.0;
inline constexpr std::size_t kElements = 40;
inline constexpr std::size_t kClumpNode = 11;  // 22 m below the buoy on an 80 m rope

struct SyntheticProfile {
  std::vector<double> x_m;
  std::vector<double> z_down_m;
};

// Node 0 = buoy ... node kElements = anchor at (0, h). Stronger current: buoy further
// downstream and the rope straighter; weak current: a buoyant rope bowing upstream.
inline SyntheticProfile syntheticProfile(double current_m_s, double phase_rad = 0.0,
                                         double waveHeight_m = 0.0) {
  SyntheticProfile p;
  const double tautness = 1.0 - std::exp(-2.5 * current_m_s);
  const double buoyX = 20.0 + 50.0 * tautness + 0.6 * waveHeight_m * std::sin(phase_rad);
  const double buoyZ = 0.4 + 0.5 * waveHeight_m * std::cos(phase_rad);
  const double bow = 18.0 * (1.0 - tautness);
  for (std::size_t i = 0; i <= kElements; ++i) {
    const double fromAnchor = 1.0 - static_cast<double>(i) / kElements;  // 0 anchor .. 1 buoy
    double x = buoyX * std::pow(fromAnchor, 1.0 + 0.8 * tautness) -
               bow * std::sin(M_PI * fromAnchor) * (1.0 - fromAnchor);
    double z = kDepth_m - (kDepth_m - buoyZ) * std::pow(fromAnchor, 0.7 + 0.5 * (1.0 - tautness));
    if (i <= kClumpNode) {  // the clump pulls the upper rope into a kink
      const double f = static_cast<double>(kClumpNode - i) / kClumpNode;
      z += 3.0 * (1.0 - tautness) * std::sin(M_PI * f);
    }
    p.x_m.push_back(x);
    p.z_down_m.push_back(z);
  }
  return p;
}

inline ProfileEnvelope syntheticEnvelope(double current_m_s, double waveHeight_m) {
  ProfileEnvelope envelope;
  for (int k = 0; k < 16; ++k) {
    const double phase = 2.0 * M_PI * k / 16.0;
    const SyntheticProfile p = syntheticProfile(current_m_s, phase, waveHeight_m);
    envelope.include(p.x_m, p.z_down_m);
  }
  return envelope;
}

struct SyntheticTrace {
  std::vector<double> time_s;
  std::vector<double> topTension_N;
  std::vector<double> anchorTension_N;
};

// 10 Hz, a ramp-up transient, then a wave-period oscillation with a slow drift.
inline SyntheticTrace syntheticTrace(double duration_s, double mean_N, double amplitude_N) {
  SyntheticTrace trace;
  for (int k = 0; k <= static_cast<int>(duration_s * 10.0); ++k) {
    const double t = k / 10.0;
    const double ramp = t < 20.0 ? 0.5 * (1.0 - std::cos(M_PI * t / 20.0)) : 1.0;
    const double transient = 0.4 * mean_N * std::exp(-t / 15.0) * std::cos(0.9 * t);
    const double wave = amplitude_N * ramp *
                        (std::sin(2.0 * M_PI * t / 10.0) + 0.3 * std::sin(4.0 * M_PI * t / 10.0 + 1.0));
    trace.time_s.push_back(t);
    trace.topTension_N.push_back(mean_N + transient + wave + 0.02 * mean_N * std::sin(0.05 * t));
    trace.anchorTension_N.push_back(0.8 * mean_N + 0.7 * transient + 0.6 * wave);
  }
  return trace;
}

struct SyntheticSparRun {
  std::vector<double> time_s;
  std::vector<double> tilt_deg;
  std::vector<double> heelDirection_deg;
  std::vector<double> freeboard_m;
};

// A storm-like spar, 10 Hz over 600 s, everything ramped in over 20 s: its axis leans 3° towards
// 60° (wind and current) and rocks with 8 s waves going towards 30°, 1.5° each way, 10.5° more in
// three wave groups (about t = 230, 380 and 510 s) that put the deck awash; a little roll across.
// The lean is a vector in the plan (north, east): the tilt its length, the heel direction its
// bearing.
inline SyntheticSparRun syntheticSparStorm() {
  SyntheticSparRun run;
  const auto radians = [](double degrees) { return degrees * M_PI / 180.0; };
  for (int k = 0; k <= 6000; ++k) {
    const double t = k / 10.0;
    const double ramp = t < 20.0 ? 0.5 * (1.0 - std::cos(M_PI * t / 20.0)) : 1.0;
    double group = 0.0;
    for (double centre_s : {230.0, 380.0, 510.0}) group += std::exp(-std::pow((t - centre_s) / 7.0, 2));
    const double rock_deg = ramp * (1.5 + 10.5 * group) * std::sin(2.0 * M_PI * t / 8.0);
    const double roll_deg = ramp * 0.8 * std::sin(2.0 * M_PI * t / 11.0 + 1.0);
    const double north = ramp * 3.0 * std::cos(radians(60.0)) + rock_deg * std::cos(radians(30.0)) -
                         roll_deg * std::sin(radians(30.0));
    const double east = ramp * 3.0 * std::sin(radians(60.0)) + rock_deg * std::sin(radians(30.0)) +
                        roll_deg * std::cos(radians(30.0));
    const double tilt = std::hypot(north, east);
    run.time_s.push_back(t);
    run.tilt_deg.push_back(tilt);
    run.heelDirection_deg.push_back(tilt > 0.0 ? std::atan2(east, north) * 180.0 / M_PI : 0.0);
    run.freeboard_m.push_back(0.9 - 0.05 * tilt -
                              0.35 * ramp * (1.0 + 1.5 * group) * std::sin(2.0 * M_PI * t / 8.0 + 0.5));
  }
  return run;
}

inline std::filesystem::path outputDirectory(const std::string& testName) {
  const std::filesystem::path dir = std::filesystem::path("output") / "plot_tests" / testName;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A fresh output/plot_tests/<testName>/ and a figure called name in it.
inline FigureOutput figureOutput(const std::string& testName, const std::string& name,
                                 std::vector<PlotDevice> devices = {PlotDevice::Png,
                                                                    PlotDevice::Svg}) {
  FigureOutput output;
  output.directory = outputDirectory(testName);
  output.name = name;
  output.devices = std::move(devices);
  return output;
}

}  // namespace buoysim::test
