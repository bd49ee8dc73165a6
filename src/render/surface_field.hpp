// The sea surface the renderer draws: an elevation field over the horizontal plane, given
// to the renderer as a callable so that regular, directional or irregular seas are drawn
// by the same code, and, when the field is a sum of linear waves (the Ocean's always is),
// those waves themselves, so that the renderer can draw their Lagrangian reading: the
// surface's water particles displaced horizontally as well as vertically (lagrangian_surface.hpp).
// The renderer samples it on a 2-D grid over the visible patch every frame (SurfacePatch);
// nothing in src/render calls the Ocean directly.
// Physics frame: X north, Y east (horizontal), elevation positive UP.
#pragma once

#include <functional>
#include <vector>

#include "core/sea/ocean.hpp"

namespace buoysim {

// One linear (Airy) wave of the field: eta = a cos(psi), psi = kx X + ky Y - omega t + phase.
struct SurfaceWave {
  double amplitude_m = 0.0;
  double kx_rad_m = 0.0, ky_rad_m = 0.0;
  double omega_rad_s = 0.0;
  double phase_rad = 0.0;
  // The surface particle's horizontal excursion over a: cosh(kh) / sinh(kh) = coth(kh) in
  // depth h (eq. 32 at Z = 0), 1 in deep water. It moves by -a coth(kh) sin(psi) along the
  // wave's heading while the surface rises by a cos(psi).
  double horizontal = 1.0;
};

struct SurfaceField {
  // eta(X, Y, t), metres above the mean level: the simulation's own surface.
  std::function<double(double x_m, double y_m, double t_s)> elevation_m;
  // The same field as its linear waves (empty for a field given only as a callable: it is
  // drawn lifted vertically, without the horizontal displacement); rampFactor(t) scales
  // all of them (the start-up ramp).
  std::vector<SurfaceWave> waves;
  std::function<double(double t_s)> rampFactor = [](double) { return 1.0; };
  double dominantWavelength_m = 0.0;  // sets the sampling and grid spacing; 0 = a calm sea
  double amplitude_m = 0.0;           // the largest |eta| expected: framing headroom, crest shading
};

// The physics' own ocean: its regular wave or irregular sea, in its directions.
SurfaceField oceanSurface(const Ocean& ocean);

}  // namespace buoysim
