// The sea surface the renderer draws: an elevation field over the horizontal plane, given
// to the renderer as a callable so that regular, directional or irregular seas are drawn
// by the same code. The renderer samples it on a 2-D grid over the visible patch every
// frame (SurfacePatch); nothing in src/render calls the Ocean directly.
// Physics frame: X north, Y east (horizontal), elevation positive UP.
#pragma once

#include <functional>
#include <span>

#include "core/sea/ocean.hpp"

namespace buoysim {

struct SurfaceField {
  // eta(X, Y, t), metres above the mean level. Called some 10^4 times a frame: keep it cheap.
  std::function<double(double x_m, double y_m, double t_s)> elevation_m;
  // Optional, the same on the grid x_i = x0 + i dx (i < nx), y_j = y0 + j dy (j < ny) into
  // out[j nx + i]: much cheaper for a sea of many components (Ocean::elevationGrid_m).
  std::function<void(double x0_m, double dx_m, int nx, double y0_m, double dy_m, int ny, double t_s,
                     std::span<double> out_m)>
      elevationGrid_m;
  double dominantWavelength_m = 0.0;  // sets the sampling and grid spacing; 0 = a calm sea
  double amplitude_m = 0.0;           // the largest |eta| expected: framing headroom, crest shading
};

// The physics' own ocean: its regular wave or irregular sea, in its directions.
SurfaceField oceanSurface(const Ocean& ocean);

}  // namespace buoysim
