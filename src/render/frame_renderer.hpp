// Draws Frames of one scene into pictures: sky, the sea surface over the seabed (or the
// side view's section), the buoy, rope, clump and anchor, and the overlay. Owns its OpenGL context;
// one renderer per thread. Deterministic: the same frame gives the same pixels.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis/watch_circle.hpp"
#include "core/frame.hpp"
#include "core/model/model.hpp"
#include "core/vec3.hpp"
#include "render/camera.hpp"
#include "render/colormap.hpp"
#include "render/frame_painter.hpp"
#include "render/hud_overlay.hpp"
#include "render/render_settings.hpp"
#include "render/skyline_band.hpp"
#include "render/surface_field.hpp"
#include "render/system_bounds.hpp"
#include "video/rgba_image.hpp"

namespace buoysim {

struct RendererOptions {
  std::filesystem::path shaderDirectory;  // empty: findShaderDirectory's search
  std::filesystem::path fontDirectory = "/usr/share/fonts/truetype/dejavu";
  // The sea drawn; empty: the model's own ocean (oceanSurface), the field the physics used.
  std::optional<SurfaceField> surface;
  // The buoy's node 0 (physics X, Y, Z down) at the extremes of its motion over the video
  // (ReportPreview::buoyExtremes_m): the framing holds the buoy there too.
  std::vector<Vec3> buoyExtremes_m;
  // The buoy's watch circle over the video, drawn on the water in the plan view (top).
  std::optional<WatchCircle> watchCircle;
  // The line's top is a prescribed fairlead (another simulator's run): a marker, no buoy.
  bool fairleadTop = false;
};

// Width and height made even (yuv420p needs it) and at least 16 pixels.
int evenPixels(int pixels);

class FrameRenderer final : public FramePainter {
 public:
  // `reference` (normally the static equilibrium) fixes the framing and, unless the settings
  // give one, the tension scale, for the whole video. Throws RenderError.
  FrameRenderer(const Model& model, const RenderSettings& settings, const std::string& title, const Frame& reference,
                const RendererOptions& options = {});
  ~FrameRenderer() override;
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // Renders a frame (draw, then picture); the picture stays valid until the next call.
  const RgbaImage& render(const Frame& frame) override;
  // Draws the frame and hands it to llvmpipe's rasterizer threads (glFlush), which go on
  // while the caller does other work (the report's panels, benchmarks of the GL work alone).
  void draw(const Frame& frame);
  // The frame drawn last, read back (once the rasterizer is done); valid until the next call.
  const RgbaImage& picture();

  int width() const override;
  int height() const override;
  int samples() const;
  const TensionScale& tensionScale() const { return scale_; }
  CameraView viewOf(const Frame& frame) const;
  // The point the camera rig frames and the follow camera orbits: the buoy's centre, or where
  // a spar's axis meets the sea.
  Eigen::Vector3f followTarget(const Frame& frame) const;
  const PixelRect& colourBar() const;
  // The picture's rows whose background the last draw smoothed, where the sea's outline can
  // stand against the sky (skyline_band.hpp); empty: none.
  const NdcRows& smoothedRows() const { return smoothedRows_; }

 private:
  struct Gpu;  // context, programs, meshes: everything that needs GL headers
  const Model& model_;
  std::string title_;
  TensionScale scale_;
  SurfaceField surface_;
  SystemBounds bounds_;
  std::optional<WatchCircle> watchCircle_;
  NdcRows smoothedRows_;
  bool fairleadTop_ = false;
  bool follows_ = false;  // the follow preset: its eye rides the waves with the buoy
  std::unique_ptr<Gpu> gpu_;
  RgbaImage image_;
};

}  // namespace buoysim
