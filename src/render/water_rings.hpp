// The sea surface seen in perspective: rings of cells around the eye's ground point, only
// over the azimuths the camera can see, their size growing with the distance from the eye
// (as a pixel's footprint grows) but never below half a texel of the surface patch near the
// eye, where the crests are resolved. Across the view the cells span kArcPerDistance of
// their distance (half a degree: a crest's outline against the horizon steps by under a
// pixel from one to the next) where the relief is drawn, kFlatArcPerDistance beyond it
// (common.glsl reliefWeight: the sea's mesh is flat there), along it kDepthPerDistance (seen at a grazing angle, depth
// shrinks on the screen; it need only resolve the waves), and never less than a pixel of the
// picture tall: near the horizon the rings would crowd into a few rows of pixels, each
// triangle smaller than a pixel, and llvmpipe pays for every triangle it sets up. Out to the
// patch's far side the
// cells carry the relief; beyond it, where the sea is flat, they grow by half a ring at a
// time to the horizon (the last ring lies beyond the far plane: GL_DEPTH_CLAMP). Rings halve
// their number of sectors towards the eye wherever their arcs would come out shorter than
// needed; the triangles between two such rings share every vertex (no T-junction, so no
// crack shows the sky). Built once for a camera, relative to its eye's
// ground point: a follow camera's mesh moves with its eye (water.vert's meshOrigin), which
// at these cell sizes does not make the relief swim. The cells stay moderate: llvmpipe is
// geometry-bound on dense grids and slow on slivers (PLATFORM.md).
#pragma once

#include "render/camera.hpp"
#include "render/water_mesh.hpp"

namespace buoysim {

struct WaterRingsLayout {
  double nearest_m = 0.0;    // the first ring (0: a fan round the eye's ground point)
  double reliefEnd_m = 0.0;  // the fine rings end here
  double coverEnd_m = 0.0;   // the growing rings end here (then the horizon's ring, if it shows)
  double minCell_m = 1.0;
  double firstAzimuth_rad = 0.0, lastAzimuth_rad = 0.0;  // world azimuth atan2(z, x); a full turn when they span 2 pi
  int sectors = 0;                                       // of the outer rings
  bool horizonVisible = true;
};

class WaterRings {
 public:
  // For `view` (the reference frame's), around a patch of `patch`'s spacing that lies within
  // reliefReach_m of the eye's ground point wherever the eye goes; the eye may sink up to
  // heave_m below the reference's (a follow camera's buoy in a trough) and crests rise up to
  // amplitude_m; the picture's pixels span pixel_rad; beyond flatBeyond_m from the eye the
  // mesh carries no relief.
  WaterRings(const CameraView& view, double patchSpacing_m, double reliefReach_m, double amplitude_m, double heave_m,
             double pixel_rad, double flatBeyond_m);

  const WaterRingsLayout& layout() const { return layout_; }
  // The mesh, relative to the eye's ground point.
  void build(WaterGrid& grid) const;

  // A cell's depth and its width over its distance from the eye.
  static constexpr double kDepthPerDistance = 0.05;
  static constexpr double kArcPerDistance = 0.01;
  static constexpr double kFlatArcPerDistance = 0.03;
  static constexpr double kFarGrowth = 1.5;
  static constexpr double kHorizonReach_m = 30000.0;
  static constexpr double kHorizonRing_m = 2.0e6;

 private:
  // The rings' radii from the first to the last.
  std::vector<double> radii() const;
  // A ring's depth and its sectors' wanted arc at radius r.
  double depthAt(double r_m) const;
  double arcAt(double r_m) const;

  WaterRingsLayout layout_;
  double eyeHeight_m_ = 0.0;
  double pixel_rad_ = 0.0;
  double flatBeyond_m_ = 0.0;
};

}  // namespace buoysim
