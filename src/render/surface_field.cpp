#include "render/surface_field.hpp"

#include <cmath>

#include "core/sea/startup_ramp.hpp"

namespace buoysim {

namespace {

// coth(kh) without overflow in deep water: (1 + e^{-2kh}) / (1 - e^{-2kh}).
double surfaceExcursion(double k_rad_m, double depth_m) {
  const double bottom = std::exp(-2.0 * k_rad_m * depth_m);
  return (1.0 + bottom) / (1.0 - bottom);
}

}  // namespace

SurfaceField oceanSurface(const Ocean& ocean) {
  SurfaceField field;
  // The ocean outlives the renderer (both belong to the caller's Model).
  field.elevation_m = [&ocean](double x_m, double y_m, double t_s) { return ocean.elevation_m(x_m, y_m, t_s); };
  if (const IrregularSea* sea = ocean.irregularSea()) {
    for (const WaveComponent& c : sea->components()) {
      field.waves.push_back({c.amplitude_m, c.k_rad_m * std::cos(c.direction_rad), c.k_rad_m * std::sin(c.direction_rad),
                             c.omega_rad_s, c.phase_rad, surfaceExcursion(c.k_rad_m, ocean.depth_m())});
    }
  } else if (ocean.hasWaves()) {
    // Ocean::phase_rad: k (X cos theta_w + Y sin theta_w) - omega t.
    const double k = ocean.waveNumber_rad_m();
    field.waves.push_back({0.5 * ocean.waveHeight_m(), k * ocean.waveHeading().x(), k * ocean.waveHeading().y(),
                           ocean.angularFrequency_rad_s(), 0.0, surfaceExcursion(k, ocean.depth_m())});
  }
  const double ramp_s = ocean.rampDuration_s();
  field.rampFactor = [ramp_s](double t_s) { return startupRamp(t_s, ramp_s); };
  field.dominantWavelength_m = ocean.hasWaves() ? ocean.wavelength_m() : 0.0;
  // An irregular sea's crests reach about H_s (the largest of some hundred waves, 1.86 H_s
  // crest to trough); a regular wave's H / 2.
  field.amplitude_m = (ocean.irregularSea() != nullptr ? 1.0 : 0.5) * ocean.waveHeight_m();
  return field;
}

}  // namespace buoysim
