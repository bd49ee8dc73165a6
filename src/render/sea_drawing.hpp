// The sea as the GPU draws it, for FrameRenderer: the surface patch at the frame's time and
// its textures (elevation and slopes, the whitecaps' cover, the wind's ripples, the seabed's
// sand, foam's texture), the mesh that carries it (rings round a perspective view's eye, a
// grid under the orthographic views), and the uniforms of common.glsl that describe it to
// every scene program. Needs the renderer's GL context current.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/frame.hpp"
#include "core/model/model.hpp"
#include "render/camera.hpp"
#include "render/gl.hpp"
#include "render/gpu_mesh.hpp"
#include "render/shader_program.hpp"
#include "render/streamed_texture.hpp"
#include "render/surface_field.hpp"
#include "render/surface_patch.hpp"
#include "render/system_bounds.hpp"
#include "render/water_mesh.hpp"
#include "render/water_rings.hpp"
#include "render/wind_ripples.hpp"

namespace buoysim {

class SeaDrawing {
 public:
  // The texture units the sea's textures take (FrameRenderer keeps 0 for the font atlas and
  // 4 for the background picture).
  static constexpr int kSurfaceUnit = 1, kSeabedUnit = 2, kRippleUnit = 3, kFoamCoverUnit = 5, kFoamPatternUnit = 6;

  // `relief`: the mesh lifted to the surface (RenderSettings::seaRelief); `referenceView`
  // places a perspective view's rings, whose eye roams the system when `follows`;
  // `backgroundHeight` is the rows of the picture the sea is drawn into.
  SeaDrawing(const SurfaceField& surface, const SystemBounds& bounds, bool relief, const CameraView& referenceView,
             bool follows, int backgroundHeight);
  ~SeaDrawing();
  SeaDrawing(const SeaDrawing&) = delete;
  SeaDrawing& operator=(const SeaDrawing&) = delete;

  // The sea at time t (the hull's waterline held on the simulated elevation) into the
  // textures, bound to their units.
  void advance(double t_s, const std::optional<SurfacePatch::Waterline>& waterline);
  // The sea's uniforms of common.glsl for `view`, into `program` (in use).
  void setUniforms(const ShaderProgram& program, const CameraView& view) const;
  // The water mesh's uniforms of water.vert for `view` (water's program in use), then the mesh.
  void drawSurface(const ShaderProgram& water, const CameraView& view) const;

  // Whether a crest may stand between the eye and some point of the system (its nodes and
  // the float): the sight line from a point below the highest crest rises no more steeply
  // than the sea's steepest slope (with object.vert's margin) somewhere. A gentle swell seen
  // from above hides nothing: its objects need not sample the sea.
  bool crestsMayHide(const CameraView& view, const Model& model, const Frame& frame) const;

  const SurfacePatch& patch() const { return patch_; }
  const WaterMesh& waterMesh() const { return waterMesh_; }

 private:
  // The distances from the eye out to which the relief is drawn in full, and beyond which
  // not at all (common.glsl reliefWeight).
  Eigen::Vector2f reliefReach(const CameraView& view) const;

  int backgroundHeight_;
  SurfacePatch patch_;
  WaterMesh waterMesh_;
  WindRipples ripples_;
  StreamedTexture surfaceTexture_, rippleTexture_, foamTexture_;
  float reliefScale_;
  float slopeGain_;
  Eigen::Vector2f foamAlong_;  // the waves' mean heading, world (x, z)
  double significantCrest_m_;
  std::optional<WaterRings> rings_;  // the perspective views' sea, round their eye
  GpuMesh mesh_;
  GLuint seabedTexture_ = 0;
  GLuint foamPatternTexture_ = 0;
  std::vector<std::vector<std::uint8_t>> rippleLevels_;  // scratch
};

}  // namespace buoysim
