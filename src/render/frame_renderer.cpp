#include "render/frame_renderer.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <tuple>

#include "render/gl.hpp"
#include "render/gl_context.hpp"
#include "render/gpu_mesh.hpp"
#include "render/render_error.hpp"
#include "render/render_target.hpp"
#include "render/shader_locator.hpp"
#include "render/shader_program.hpp"
#include "render/system_mesh.hpp"
#include "render/water_mesh.hpp"

namespace buoysim {

namespace {

// Texture units: 0 the font atlas, 1 the surface elevation eta(x).
constexpr int kFontUnit = 0;
constexpr int kSurfaceUnit = 1;
// Sun high behind the default camera's left shoulder: the buoy and rope are front-lit.
const Eigen::Vector3f kSunDirection = Eigen::Vector3f(-0.35f, 0.80f, 0.50f).normalized();
const Eigen::Vector4f kSurfaceLine(0.80f, 0.90f, 0.94f, 1.0f);  // the side view's water line
constexpr float kVisibility_m = 170.0f;  // clear ocean water, so the whole line stays visible

// The pixels covered by meshes' vertices (plus a margin for the anti-aliased edges), or
// the whole picture if a vertex lies behind the camera.
PixelBox coveredPixels(std::initializer_list<const MeshData*> meshes, const CameraView& view, int width, int height) {
  constexpr float kMargin_px = 3.0f;
  Eigen::Vector2f low(1e9f, 1e9f), high(-1e9f, -1e9f);
  for (const MeshData* mesh : meshes) {
    for (const MeshVertex& v : mesh->vertices) {
      const Eigen::Vector3f p(v.position[0], v.position[1], v.position[2]);
      if ((view.clipFromWorld * p.homogeneous()).w() <= 0.0f) return {0, 0, width, height};
      const Eigen::Vector2f pixel = view.toPixel(p, width, height);
      low = low.cwiseMin(pixel);
      high = high.cwiseMax(pixel);
    }
  }
  if (low.x() > high.x()) return {};
  const auto h = static_cast<float>(height);
  const auto clampTo = [](float value, int limit) { return std::clamp(static_cast<int>(value), 0, limit); };
  // Pixel rows run down from the top; GL's from the bottom.
  return {clampTo(std::floor(low.x() - kMargin_px), width), clampTo(std::floor(h - high.y() - kMargin_px), height),
          clampTo(std::ceil(high.x() + kMargin_px), width), clampTo(std::ceil(h - low.y() + kMargin_px), height)};
}

struct SkyVertex {
  float ndc[2];
  float direction[3];
};

}  // namespace

int evenPixels(int pixels) { return std::max(16, pixels - pixels % 2); }

SystemBounds systemBounds(const Model& model, const Frame& reference) {
  SystemBounds bounds;
  const double radius_m = 0.5 * model.buoy.diameter_m;
  bounds.xMin_m = model.anchor_m.x();
  bounds.xMax_m = model.anchor_m.x();
  for (const double x : reference.nodeX_m) {
    bounds.xMin_m = std::min(bounds.xMin_m, x - radius_m);
    bounds.xMax_m = std::max(bounds.xMax_m, x + radius_m);
  }
  const double buoyTop_m = reference.nodeZ_m.empty() ? 0.0 : -reference.nodeZ_m.front() + model.buoy.height_m;
  const double amplitude_m = 0.5 * model.ocean.waveHeight_m();
  bounds.yMin_m = -model.ocean.depth_m();
  bounds.yMax_m = std::max(buoyTop_m + model.buoy.mastHeight_m, 0.0) + amplitude_m + 0.5;
  // Room for the surge and heave of the dynamics around the reference.
  const double margin_m = 0.04 * std::max(bounds.xMax_m - bounds.xMin_m, bounds.yMax_m - bounds.yMin_m);
  bounds.xMin_m -= margin_m + amplitude_m;
  bounds.xMax_m += margin_m + amplitude_m;
  bounds.yMin_m -= 0.5 * margin_m;
  return bounds;
}

struct FrameRenderer::Gpu {
  Gpu(const Model& model, const VideoDef& video, const CameraDef& camera, const SystemBounds& bounds,
      const TensionScale& scale, const RendererOptions& options)
      : shaderDirectory(findShaderDirectory(options.shaderDirectory)),
        sky(shaderDirectory, "sky.vert", "sky.frag"),
        water(shaderDirectory, "water.vert", "water.frag"),
        section(shaderDirectory, "scene.vert", "section.frag"),
        object(shaderDirectory, "scene.vert", "object.frag"),
        overlay(shaderDirectory, "overlay.vert", "overlay.frag"),
        target(evenPixels(video.width), evenPixels(video.height), std::min(video.msaa, context.maxSamples())),
        skyMesh(sizeof(SkyVertex), {{2, offsetof(SkyVertex, ndc)}, {3, offsetof(SkyVertex, direction)}}),
        seaMesh(GpuMesh::forMeshVertices()),
        solidMesh(GpuMesh::forMeshVertices()),
        ropeMesh(GpuMesh::forMeshVertices()),
        glowMesh(GpuMesh::forMeshVertices()),
        lineMesh(GpuMesh::forMeshVertices()),
        hud(target.width(), target.height(), scale, options.fontDirectory),
        waterMesh(model.ocean, bounds),
        rig(camera, bounds, target.width(), target.height(), model.buoy.height_m) {
    glGenTextures(1, &surfaceTexture);
    glBindTexture(GL_TEXTURE_1D, surfaceTexture);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_R32F, WaterMesh::kElevationSamples, 0, GL_RED, GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    throwOnGlError("renderer set-up");
  }
  // The members' GL objects are deleted after this body, in this context.
  ~Gpu() {
    context.makeCurrent();
    glDeleteTextures(1, &surfaceTexture);
  }

  // A screen-space grid from skyBottom (NDC) to the top; each vertex carries its view ray.
  void buildSky(const CameraView& view, float skyBottom) {
    constexpr int kColumns = 8, kRows = 12;
    std::vector<SkyVertex> vertices;
    std::vector<std::uint32_t> indices;
    for (int j = 0; j <= kRows; ++j) {
      const float y = skyBottom + (1.0f - skyBottom) * static_cast<float>(j) / kRows;
      for (int i = 0; i <= kColumns; ++i) {
        const float x = -1.0f + 2.0f * static_cast<float>(i) / kColumns;
        const Eigen::Vector3f d = view.skyDirection(x, y);
        vertices.push_back({{x, y}, {d.x(), d.y(), d.z()}});
      }
    }
    for (std::uint32_t j = 0; j < kRows; ++j) {
      for (std::uint32_t i = 0; i < kColumns; ++i) {
        const std::uint32_t a = j * (kColumns + 1) + i;
        indices.insert(indices.end(), {a, a + 1, a + kColumns + 2, a, a + kColumns + 2, a + kColumns + 1});
      }
    }
    skyMesh.upload(vertices.data(), vertices.size(), indices);
  }

  // Uniforms of common.glsl, the same for every scene program of a frame.
  void setShared(const ShaderProgram& program, const CameraView& view, double depth_m) const {
    program.use();
    program.set("clipFromWorld", view.clipFromWorld);
    program.set("eyePosition_m", view.eye_m);
    program.set("sunDirection", kSunDirection);
    program.set("sideView", view.orthographic ? 1 : 0);
    program.set("depth_m", static_cast<float>(depth_m));
    program.set("visibility_m", kVisibility_m);
    program.set("surfaceElevation", kSurfaceUnit);
    program.set("surfaceRange_m", Eigen::Vector2f(static_cast<float>(waterMesh.sampledXMin_m()),
                                                  static_cast<float>(waterMesh.sampledXMax_m())));
  }

  GlContext context;  // first: everything below needs it current
  std::filesystem::path shaderDirectory;
  ShaderProgram sky, water, section, object, overlay;
  RenderTarget target;
  GpuMesh skyMesh, seaMesh, solidMesh, ropeMesh, glowMesh, lineMesh;
  OverlayBatch overlayBatch;
  HudOverlay hud;
  WaterMesh waterMesh;
  CameraRig rig;
  GLuint surfaceTexture = 0;
  MeshData seaData, surfaceLine;  // scratch, reused every frame
  SystemMeshes system;
  std::vector<float> elevation_m;
};

FrameRenderer::FrameRenderer(const Model& model, const VideoDef& video, const CameraDef& camera,
                             const std::string& title, const Frame& reference, const RendererOptions& options)
    : model_(model), title_(title), bounds_(systemBounds(model, reference)) {
  if (reference.nodeCount() < 2) throw RenderError("the reference frame has no rope nodes");
  if (video.tension_max_N > video.tension_min_N) {
    scale_ = {video.tension_min_N, video.tension_max_N};
  } else {
    const auto& tensions = reference.elementTension_N;
    scale_ = TensionScale::automatic(tensions.empty() ? 0.0 : *std::max_element(tensions.begin(), tensions.end()));
  }
  gpu_ = std::make_unique<Gpu>(model, video, camera, bounds_, scale_, options);
  image_ = RgbaImage(gpu_->target.width(), gpu_->target.height());
}

FrameRenderer::~FrameRenderer() = default;

int FrameRenderer::width() const { return gpu_->target.width(); }
int FrameRenderer::height() const { return gpu_->target.height(); }
int FrameRenderer::samples() const { return gpu_->target.samples(); }
const PixelRect& FrameRenderer::colourBar() const { return gpu_->hud.colourBar(); }

CameraView FrameRenderer::viewOf(const Frame& frame) const { return gpu_->rig.viewAt(buoyCentre(model_, frame)); }

void FrameRenderer::draw(const Frame& frame) {
  Gpu& g = *gpu_;
  g.context.makeCurrent();
  const CameraView view = viewOf(frame);
  const double depth_m = model_.ocean.depth_m();

  g.waterMesh.sampleElevation(frame.time_s, g.elevation_m);
  glActiveTexture(GL_TEXTURE0 + kSurfaceUnit);
  glBindTexture(GL_TEXTURE_1D, g.surfaceTexture);
  glTexSubImage1D(GL_TEXTURE_1D, 0, 0, WaterMesh::kElevationSamples, GL_RED, GL_FLOAT, g.elevation_m.data());

  // Background: sky and sea cover every pixel, so nothing needs clearing.
  g.target.bindForBackground();
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);

  // Sky: only above (a little below) the horizon; the sea covers the rest.
  const float skyBottom = std::clamp(view.horizonNdcY() - 0.1f, -1.0f, 1.0f);
  if (skyBottom < 1.0f) {
    g.buildSky(view, skyBottom);
    g.setShared(g.sky, view, depth_m);
    g.skyMesh.draw();
  }

  // The sea: the lit surface in perspective, the section through it in the side view.
  // It writes no depth: submerged objects, drawn next, apply the water's optics themselves.
  if (view.orthographic) {
    const float halfWidth_m = view.orthoHalfHeight_m * view.aspect * 1.05f;
    g.waterMesh.buildSection(frame.time_s, view.eye_m.x() - halfWidth_m, view.eye_m.x() + halfWidth_m, -100.0f,
                             g.seaData);
    g.setShared(g.section, view, depth_m);
  } else {
    g.waterMesh.build(frame.time_s, g.seaData);
    g.setShared(g.water, view, depth_m);
    g.water.set("time_s", static_cast<float>(frame.time_s));
  }
  g.seaMesh.upload(g.seaData);
  g.seaMesh.draw();

  // Foreground, anti-aliased: buoy, rope, clump, anchor (and the side view's water line).
  const Eigen::Vector3f ropeMiddle = nodePosition(frame, frame.nodeCount() / 2);
  const SystemLook look =
      systemLookFor(model_, view.metresPerPixel(ropeMiddle, g.target.height()), g.target.height(), frame.time_s);
  buildSystemMeshes(model_, frame, scale_, look, g.system);
  g.surfaceLine.clear();
  if (view.orthographic) {
    const float halfWidth_m = view.orthoHalfHeight_m * view.aspect * 1.05f;
    const float lineThickness_m = 2.0f * view.metresPerPixel(ropeMiddle, g.target.height());
    g.waterMesh.appendSurfaceLine(frame.time_s, view.eye_m.x() - halfWidth_m, view.eye_m.x() + halfWidth_m,
                                  lineThickness_m, -2.0f, kSurfaceLine, g.surfaceLine);
  }
  const int width = g.target.width(), height = g.target.height();
  const PixelBox regions[] = {
      coveredPixels({&g.system.solids, &g.system.rope, &g.system.glowing}, view, width, height),
      coveredPixels({&g.surfaceLine}, view, width, height)};
  g.target.beginForeground(regions);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  g.setShared(g.object, view, depth_m);
  // (mesh, emission, shininess): lit solids; the rope mostly in its map colour; the lamp.
  const std::tuple<GpuMesh&, const MeshData&, float, float> layers[] = {
      {g.solidMesh, g.system.solids, 0.0f, 40.0f}, {g.ropeMesh, g.system.rope, 0.6f, 0.0f},
      {g.glowMesh, g.system.glowing, 1.0f, 0.0f}, {g.lineMesh, g.surfaceLine, 1.0f, 0.0f}};
  for (const auto& [mesh, data, emission, shininess] : layers) {
    g.object.set("emission", emission);
    g.object.set("shininess", shininess);
    mesh.upload(data);
    mesh.draw();
  }

  g.target.endForeground(regions);

  // Overlay, single-sampled: glyphs come anti-aliased from the atlas.
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  const HudReadings readings{title_,
                             frame.time_s,
                             model_.ocean.waveHeight_m(),
                             model_.ocean.wavePeriod_s(),
                             model_.ocean.current().surfaceSpeed_m_s(),
                             frame.topTension_N(),
                             view.orthographic ? view.metresPerPixel(ropeMiddle, g.target.height()) : 0.0};
  g.hud.build(readings, g.overlayBatch);
  g.overlay.use();
  g.overlay.set("viewport_px", Eigen::Vector2f(static_cast<float>(g.target.width()), static_cast<float>(g.target.height())));
  g.overlay.set("fontAtlas", kFontUnit);
  g.hud.bindFont(kFontUnit);
  g.overlayBatch.draw();
  glDisable(GL_BLEND);
  throwOnGlError("frame drawing");
}

const RgbaImage& FrameRenderer::render(const Frame& frame) {
  draw(frame);  // makes the context current
  gpu_->target.readInto(image_);
  return image_;
}

}  // namespace buoysim
