#include "render/surface_field.hpp"

namespace buoysim {

SurfaceField oceanSurface(const Ocean& ocean) {
  SurfaceField field;
  // The ocean outlives the renderer (both belong to the caller's Model).
  field.elevation_m = [&ocean](double x_m, double y_m, double t_s) { return ocean.elevation_m(x_m, y_m, t_s); };
  field.elevationGrid_m = [&ocean](double x0_m, double dx_m, int nx, double y0_m, double dy_m, int ny, double t_s,
                                   std::span<double> out_m) {
    ocean.elevationGrid_m(x0_m, dx_m, nx, y0_m, dy_m, ny, t_s, out_m);
  };
  field.dominantWavelength_m = ocean.hasWaves() ? ocean.wavelength_m() : 0.0;
  // An irregular sea's crests reach about H_s (the largest of some hundred waves, 1.86 H_s
  // crest to trough); a regular wave's H / 2.
  field.amplitude_m = (ocean.irregularSea() != nullptr ? 1.0 : 0.5) * ocean.waveHeight_m();
  return field;
}

}  // namespace buoysim
