#include "render/surface_field.hpp"

namespace buoysim {

SurfaceField oceanSurface(const Ocean& ocean) {
  SurfaceField field;
  // The ocean outlives the renderer (both belong to the caller's Model).
  field.elevation_m = [&ocean](double x_m, double y_m, double t_s) { return ocean.elevation_m(x_m, y_m, t_s); };
  field.dominantWavelength_m = ocean.hasWaves() ? ocean.wavelength_m() : 0.0;
  field.amplitude_m = 0.5 * ocean.waveHeight_m();
  return field;
}

}  // namespace buoysim
