// A known scene for the renderer's tests: the paper's system (as scenes/paper.yaml) and a
// hand-made Frame of it whose geometry is known exactly, so that the tests do not depend
// on the solver.
#pragma once

#include <cmath>

#include "core/frame.hpp"
#include "core/model/model.hpp"
#include "render/render_settings.hpp"

namespace buoysim::test {

inline ModelDef paperModelDef() {
  ModelDef def;
  def.line.elements = 40;
  def.line.segments.push_back(SegmentDef{});  // 80 m synthetic rope, the project's defaults
  def.line.clumps.push_back(ClumpDef{});      // 54 kg, 22 m below the buoy
  return def;
}

// The storm scene's sea (scenes/storm.yaml) over the paper's system: a short-crested
// JONSWAP sea, H_s 3 m, T_p 9 s, gamma 3.3, spreading s = 8, 200 components, seed 1.
inline ModelDef stormModelDef() {
  ModelDef def = paperModelDef();
  def.waves.type = WaveType::Jonswap;
  def.waves.height_m = 3.0;
  def.waves.period_s = 9.0;
  def.waves.peak_enhancement = 3.3;
  def.waves.spreading = 8.0;
  def.waves.components = 200;
  def.waves.seed = 1;
  def.waves.ramp_s = 20.0;
  return def;
}

// A catenary-like profile from the buoy at x = 55 m down to the anchor at (0, h), the buoy
// floating with a 0.45 m draft on the wave, tension growing linearly from the buoy down.
inline Frame syntheticFrame(const Model& model, double time_s, double topTension_N = 600.0,
                            double bottomTension_N = 700.0) {
  Frame frame;
  frame.time_s = time_s;
  const int elements = model.elementCount();
  const double buoyX_m = 55.0, draft_m = 0.45;
  const double eta_m = model.ocean.elevation_m(buoyX_m, 0.0, time_s);
  const double buoyZ_m = draft_m - eta_m;
  const double depth_m = model.ocean.depth_m();
  for (int i = 0; i <= elements; ++i) {
    const double s = static_cast<double>(i) / elements;  // 0 at the buoy, 1 at the anchor
    frame.nodeX_m.push_back(buoyX_m * (1.0 - s));
    frame.nodeY_m.push_back(0.0);
    frame.nodeZ_m.push_back(buoyZ_m + (depth_m - buoyZ_m) * std::pow(s, 0.7));
  }
  for (int e = 0; e < elements; ++e) {
    const double s = (e + 0.5) / elements;
    frame.elementTension_N.push_back(topTension_N + (bottomTension_N - topTension_N) * s);
    frame.elementStrain.push_back(0.01);
  }
  frame.buoyDraft_m = draft_m;
  frame.surfaceElevation_m = eta_m;
  return frame;
}

// A regular wave's Lagrangian reading (Gerstner's wave) drawn at a fixed point X, the truth
// the renderer's surface is tested against: the label X0 whose particle is at X solves
// X0 - a coth(kh) sin(k X0 - omega t) = X (Newton's method here), and the surface there
// stands at a cos(k X0 - omega t), raised by meanLevel_m (what the picture puts back).
inline double gerstnerElevation_m(double a_m, double k_rad_m, double omega_rad_s, double coth, double x_m, double t_s,
                                  double meanLevel_m = 0.0) {
  double x0 = x_m;
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double phase = k_rad_m * x0 - omega_rad_s * t_s;
    x0 -= (x0 - a_m * coth * std::sin(phase) - x_m) / (1.0 - a_m * coth * k_rad_m * std::cos(phase));
  }
  return a_m * std::cos(k_rad_m * x0 - omega_rad_s * t_s) + meanLevel_m;
}

// The picture of a small, fast test render: a fixed colour scale, the default camera.
inline RenderSettings testPicture(int width = 640, int height = 360, int msaa = 4,
                                  ViewPreset preset = ViewPreset::Perspective) {
  RenderSettings settings;
  settings.width_px = width;
  settings.height_px = height;
  settings.msaa = msaa;
  settings.tensionScale = TensionScale{0.0, 1000.0};
  settings.camera.preset = preset;
  return settings;
}

// A follow camera's picture: 4x MSAA, a 40 degree field, looking from azimuth -60 degrees.
inline RenderSettings followPicture(int width, int height, double elevation_deg, double distance_m) {
  RenderSettings picture = testPicture(width, height, 4, ViewPreset::Follow);
  picture.camera.elevation_deg = elevation_deg;
  picture.camera.distance_m = distance_m;
  picture.camera.fov_deg = 40.0;
  picture.camera.azimuth_deg = -60.0;
  return picture;
}

// The frame rate of the test videos.
inline constexpr double kTestFps = 10.0;

}  // namespace buoysim::test
