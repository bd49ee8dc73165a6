// The background picture's edges smoothed where the sea's outline stands against the sky
// (skyline_band.hpp, smooth_edges.frag), and those rows drawn scaled up into the picture
// over the plain background.
#pragma once

#include <filesystem>

#include "render/gpu_mesh.hpp"
#include "render/render_target.hpp"
#include "render/shader_program.hpp"
#include "render/skyline_band.hpp"

namespace buoysim {

class SkylineSmoothing {
 public:
  explicit SkylineSmoothing(const std::filesystem::path& shaderDirectory);

  // Smooths the edges of the background picture (bound to texture unit `unit`, read from
  // target.backgroundTexture()) in `rows` and a background row beyond, into the target's
  // smoothed copy; leaves that copy bound for drawing into.
  void smooth(const RenderTarget& target, const NdcRows& rows, int unit);
  // Draws `rows` of the smoothed copy into the bound picture with the upscaling program in
  // use (its sampler on texture unit `unit`).
  void drawRows(const RenderTarget& target, const NdcRows& rows, int unit);

 private:
  void uploadBand(float bottom, float top);

  ShaderProgram program_;
  GpuMesh band_;
};

}  // namespace buoysim
