#include "render/frame_renderer.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <tuple>

#include <fmt/format.h>

#include "core/bearing.hpp"
#include "render/gl.hpp"
#include "render/gl_context.hpp"
#include "render/gpu_mesh.hpp"
#include "render/lantern_halo.hpp"
#include "render/render_error.hpp"
#include "render/render_target.hpp"
#include "render/procedural_textures.hpp"
#include "render/shader_locator.hpp"
#include "render/shader_program.hpp"
#include "render/spar_mesh.hpp"
#include "render/streamed_texture.hpp"
#include "render/surface_patch.hpp"
#include "render/system_mesh.hpp"
#include "render/watch_circle_marks.hpp"
#include "render/water_mesh.hpp"
#include "render/wind_ripples.hpp"

namespace buoysim {

namespace {

// Texture units: 0 the font atlas, 1 the sea surface patch, 2 the seabed's sand, 3 the
// wind ripples, 4 the background picture.
constexpr int kFontUnit = 0;
constexpr int kSurfaceUnit = 1;
constexpr int kSeabedUnit = 2;
constexpr int kRippleUnit = 3;
constexpr int kBackgroundUnit = 4;
constexpr int kSeabedTexels = 256;
constexpr int kRippleTexels = 64;
// The sky and the sea are drawn at this fraction of the picture's size and scaled up: their
// per-fragment optics are most of llvmpipe's work, and they vary smoothly.
constexpr double kBackgroundScale = 0.4;
// The r.m.s. slope of the wind's ripples, which no field of swell holds: those of a light
// air (Cox and Munk, 1954: slope variance 0.003 + 0.005 U for a wind of U m/s). They give
// the surface its texture, spread the sun's glint into a glitter path and keep the far
// sea's reflections soft.
constexpr float kRippleSlope = 0.06f;
constexpr float kRippleRange = 0.2f;  // the largest slope the ripple texture holds
// The sand's and the ripples' mip levels are not blended: it halves the texels fetched, and
// under the water's veil and the ripples' motion the level changes do not show.
constexpr GLint kPatternFilter = GL_LINEAR_MIPMAP_NEAREST;
// A low afternoon sun (15 degrees up) in the south-south-west (-x, -z): the default camera
// looks from the buoy's side with the sun 20 degrees to the left of its view, so the sun's
// glitter lies on the sea beyond the system and the buoy is lit from the front left.
const Eigen::Vector3f kSunDirection = Eigen::Vector3f(-0.875f, 0.26f, -0.41f).normalized();
const Eigen::Vector4f kSurfaceLine(0.80f, 0.90f, 0.94f, 1.0f);  // the side view's water line
// A lit lantern's glow (lantern_halo.hpp): warm white, its radius some lantern radii or, when
// the lantern is small in the picture, some pixels of a 720-line picture.
const Eigen::Vector4f kHaloColour(1.00f, 0.90f, 0.55f, 0.9f);
constexpr float kHaloLanterns = 6.0f;
constexpr float kHaloPixels720 = 14.0f;

// The pixels covered by meshes' vertices (plus a margin for the anti-aliased edges), or
// the whole picture if a vertex lies behind the camera. One box for all: on llvmpipe each
// region copied into and out of the multisampled buffer costs a flush of the drawing, more
// than the pixels a tighter set of boxes would save.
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

// What sets the follow camera's distance (CameraRig): the point buoy's hull height; a spar's
// larger part, above or below the waterline it has in the reference frame, which the camera
// orbits.
double followSize_m(const Model& model, const Frame& reference, const SurfaceField& sea) {
  if (!model.hasSpar) return model.buoy.height_m;
  const double waterline_m = std::clamp(sparWaterline_m(sparPlacement(model.spar, reference), sea, reference.time_s),
                                        0.0, model.spar.length_m);
  return std::max(waterline_m, sparHeight_m(model.spar) - waterline_m);
}

struct SkyVertex {
  float ndc[2];
  float direction[3];
};

}  // namespace

int evenPixels(int pixels) { return std::max(16, pixels - pixels % 2); }

struct FrameRenderer::Gpu {
  Gpu(const RenderSettings& settings, const SystemBounds& bounds, const SurfaceField& surface, const TensionScale& scale,
      const RendererOptions& options, double followSize_m)
      : shaderDirectory(findShaderDirectory(options.shaderDirectory)),
        sky(shaderDirectory, "sky.vert", "sky.frag"),
        water(shaderDirectory, "water.vert", "water.frag"),
        section(shaderDirectory, "scene.vert", "section.frag"),
        object(shaderDirectory, "object.vert", "object.frag"),
        overlay(shaderDirectory, "overlay.vert", "overlay.frag"),
        halo(shaderDirectory, "halo.vert", "halo.frag"),
        upscale(shaderDirectory, "upscale.vert", "upscale.frag"),
        target(evenPixels(settings.width_px), evenPixels(settings.height_px),
               std::min(settings.msaa, context.maxSamples()), kBackgroundScale),
        skyMesh(sizeof(SkyVertex), {{2, offsetof(SkyVertex, ndc)}, {3, offsetof(SkyVertex, direction)}}),
        screenQuad(2 * sizeof(float), {{2, 0}}),
        seaMesh(GpuMesh::forMeshVertices()),
        sectionMesh(GpuMesh::forMeshVertices()),
        solidMesh(GpuMesh::forMeshVertices()),
        ropeMesh(GpuMesh::forMeshVertices()),
        glowMesh(GpuMesh::forMeshVertices()),
        haloMesh(GpuMesh::forMeshVertices()),
        lineMesh(GpuMesh::forMeshVertices()),
        marksMesh(GpuMesh::forMeshVertices()),
        hud(target.width(), target.height(), scale, options.fontDirectory),
        patch(surface, bounds),
        waterMesh(patch, surface.dominantWavelength_m),
        ripples(kRippleTexels, kRippleSlope, kRippleRange),
        surfaceTexture(patch.size(), GL_RGBA32F, GL_RGBA, GL_FLOAT, GL_CLAMP_TO_EDGE, GL_LINEAR_MIPMAP_LINEAR),
        rippleTexture(kRippleTexels, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, GL_REPEAT, kPatternFilter),
        rig(settings.camera, bounds, target.width(), target.height(), followSize_m) {
    // The surface grid never changes: the shaders lift it to the patch's elevation.
    MeshData grid;
    waterMesh.build(grid);
    seaMesh.upload(grid);
    const float corners[] = {-1.0f, -1.0f, 1.0f, -1.0f, 1.0f, 1.0f, -1.0f, 1.0f};
    const std::uint32_t quad[] = {0, 1, 2, 0, 2, 3};
    screenQuad.upload(corners, 4, quad);
    glGenTextures(1, &seabedTexture);
    glBindTexture(GL_TEXTURE_2D, seabedTexture);
    const std::vector<std::uint8_t> sand = buoysim::seabedTexture(kSeabedTexels);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, kSeabedTexels, kSeabedTexels, 0, GL_RED, GL_UNSIGNED_BYTE, sand.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, kPatternFilter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    throwOnGlError("renderer set-up");
  }
  // The members' GL objects are deleted after this body, in this context.
  ~Gpu() {
    context.makeCurrent();
    glDeleteTextures(1, &seabedTexture);
  }

  // This frame's sea surface and wind ripples into their textures.
  void uploadSea(double t_s) {
    patch.sampleMipmapped(t_s, surfaceLevels);
    surfaceTexture.upload(surfaceLevels, kSurfaceUnit);
    ripples.at(t_s, rippleLevels);
    rippleTexture.upload(rippleLevels, kRippleUnit);
    glActiveTexture(GL_TEXTURE0 + kSeabedUnit);
    glBindTexture(GL_TEXTURE_2D, seabedTexture);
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
  void setShared(const ShaderProgram& program, const CameraView& view, double depth_m, const Eigen::Vector3f& anchor_m,
                 float anchorShadow_m) const {
    program.use();
    program.set("clipFromWorld", view.clipFromWorld);
    program.set("eyePosition_m", view.eye_m);
    program.set("viewForward", view.forward);
    program.set("orthographic", view.orthographic ? 1 : 0);
    program.set("sideView", view.section ? 1 : 0);
    program.set("sunDirection", kSunDirection);
    program.set("depth_m", static_cast<float>(depth_m));
    program.set("surfacePatch", kSurfaceUnit);
    program.set("surfaceUvScale", patch.uvScale());
    program.set("surfaceUvOffset", patch.uvOffset());
    program.set("seabedPattern", kSeabedUnit);
    program.set("seabedTile_m", kSeabedTile_m);
    program.set("ripplePattern", kRippleUnit);
    program.set("rippleSlope", kRippleSlope);
    program.set("rippleRange", kRippleRange);
    program.set("rippleTile_m", kRippleTile_m);
    program.set("anchorPosition_m", anchor_m);
    program.set("anchorShadow_m", anchorShadow_m);
  }

  GlContext context;  // first: everything below needs it current
  std::filesystem::path shaderDirectory;
  ShaderProgram sky, water, section, object, overlay, halo, upscale;
  RenderTarget target;
  GpuMesh skyMesh, screenQuad, seaMesh, sectionMesh, solidMesh, ropeMesh, glowMesh, haloMesh, lineMesh, marksMesh;
  OverlayBatch overlayBatch;
  HudOverlay hud;
  SurfacePatch patch;
  WaterMesh waterMesh;
  WindRipples ripples;
  StreamedTexture surfaceTexture, rippleTexture;
  CameraRig rig;
  GLuint seabedTexture = 0;
  // Scratch, reused every frame.
  MeshData sectionData, surfaceLine, marks, haloData;
  SystemMeshes system;
  std::vector<std::vector<float>> surfaceLevels;
  std::vector<std::vector<std::uint8_t>> rippleLevels;
};

FrameRenderer::FrameRenderer(const Model& model, const RenderSettings& settings, const std::string& title,
                             const Frame& reference, const RendererOptions& options)
    : model_(model),
      title_(title),
      surface_(options.surface ? *options.surface : oceanSurface(model.ocean)),
      watchCircle_(options.watchCircle),
      fairleadTop_(options.fairleadTop) {
  if (reference.nodeCount() < 2) throw RenderError("the reference frame has no rope nodes");
  std::vector<Eigen::Vector3f> extremes;
  for (const Vec3& bottom_m : options.buoyExtremes_m) extremes.push_back(worldPoint(bottom_m));
  bounds_ = systemBounds(model, reference, surface_.amplitude_m, extremes);
  if (settings.tensionScale) {
    scale_ = *settings.tensionScale;
  } else {
    const auto& tensions = reference.elementTension_N;
    scale_ = TensionScale::covering(tensions.empty() ? 0.0 : *std::max_element(tensions.begin(), tensions.end()));
  }
  gpu_ = std::make_unique<Gpu>(settings, bounds_, surface_, scale_, options, followSize_m(model, reference, surface_));
  image_ = RgbaImage(gpu_->target.width(), gpu_->target.height());
}

FrameRenderer::~FrameRenderer() = default;

int FrameRenderer::width() const { return gpu_->target.width(); }
int FrameRenderer::height() const { return gpu_->target.height(); }
int FrameRenderer::samples() const { return gpu_->target.samples(); }
const PixelRect& FrameRenderer::colourBar() const { return gpu_->hud.colourBar(); }

CameraView FrameRenderer::viewOf(const Frame& frame) const {
  if (model_.hasSpar && !fairleadTop_)
    return gpu_->rig.viewAt(sparWaterlinePoint(model_.spar, sparPlacement(model_.spar, frame), surface_, frame.time_s));
  return gpu_->rig.viewAt(buoyCentre(model_, frame));
}

void FrameRenderer::draw(const Frame& frame) {
  Gpu& g = *gpu_;
  g.context.makeCurrent();
  const CameraView view = viewOf(frame);
  const double depth_m = model_.ocean.depth_m();

  g.uploadSea(frame.time_s);

  // The system's meshes first: the seabed's anchor shadow follows the drawn anchor.
  const Eigen::Vector3f ropeMiddle = nodePosition(frame, frame.nodeCount() / 2);
  SystemLook look =
      systemLookFor(model_, view.metresPerPixel(ropeMiddle, g.target.height()), g.target.height(), frame.time_s);
  look.fairleadTop = fairleadTop_;
  buildSystemMeshes(model_, frame, scale_, look, surface_, g.system);
  // A spar's lit lantern glows while it stands above the sea.
  g.haloData.clear();
  Eigen::Vector3f lantern = Eigen::Vector3f::Zero();
  float haloRadius_m = 0.0f;
  if (model_.hasSpar && !fairleadTop_ && look.lightOn) {
    lantern = worldPoint(sparPlacement(model_.spar, frame).point_m(model_.spar.lightHeight_m));
    haloRadius_m = std::max(kHaloLanterns * lanternRadius_m(look),
                            kHaloPixels720 * view.metresPerPixel(lantern, g.target.height()) *
                                static_cast<float>(g.target.height()) / 720.0f);
    if (lantern.y() > surface_.elevation_m(lantern.x(), lantern.z(), frame.time_s))
      appendHalo(lantern, haloRadius_m, view, kHaloColour, g.haloData);
  }
  const Eigen::Vector3f anchor = nodePosition(frame, frame.nodeCount() - 1);
  const float anchorShadow_m = 2.5f * look.anchorHalfWidth_m;

  // Background: sky and sea cover every pixel, so nothing needs clearing.
  g.target.bindForBackground();
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);

  // Sky: only above (a little below) the horizon; the sea covers the rest.
  const float skyBottom = std::clamp(view.horizonNdcY() - 0.1f, -1.0f, 1.0f);
  if (skyBottom < 1.0f) {
    g.buildSky(view, skyBottom);
    g.setShared(g.sky, view, depth_m, anchor, anchorShadow_m);
    g.skyMesh.draw();
  }

  // The sea: the lit surface over the seabed, or the side view's section through it. It
  // writes no depth: submerged objects, drawn next, apply the water's optics themselves.
  if (view.section) {
    const float halfWidth_m = view.orthoHalfHeight_m * view.aspect * 1.05f;
    const float lowest_m = view.eye_m.y() - 1.05f * view.orthoHalfHeight_m;
    g.waterMesh.buildSection(frame.time_s, depth_m, view.eye_m.x() - halfWidth_m, view.eye_m.x() + halfWidth_m,
                             lowest_m, -100.0f, g.sectionData);
    g.setShared(g.section, view, depth_m, anchor, anchorShadow_m);
    g.sectionMesh.upload(g.sectionData);
    g.sectionMesh.draw();
  } else {
    g.setShared(g.water, view, depth_m, anchor, anchorShadow_m);
    const auto backgroundHeight = static_cast<float>(g.target.backgroundHeight());
    g.water.set("pixelFootprint", view.orthographic
                                      ? Eigen::Vector2f(0.0f, 2.0f * view.orthoHalfHeight_m / backgroundHeight)
                                      : Eigen::Vector2f(2.0f * view.tanHalfFovY / backgroundHeight, 0.0f));
    glEnable(GL_DEPTH_CLAMP);  // the grid's horizon ring lies beyond the far plane
    g.seaMesh.draw();
    glDisable(GL_DEPTH_CLAMP);
  }

  // Foreground, anti-aliased: buoy, rope, clump, anchor (and the side view's water line).
  g.surfaceLine.clear();
  if (view.section) {
    const float halfWidth_m = view.orthoHalfHeight_m * view.aspect * 1.05f;
    const float lineThickness_m = 2.0f * view.metresPerPixel(ropeMiddle, g.target.height());
    g.waterMesh.appendSurfaceLine(frame.time_s, view.eye_m.x() - halfWidth_m, view.eye_m.x() + halfWidth_m,
                                  lineThickness_m, -2.0f, kSurfaceLine, g.surfaceLine);
  }
  // The plan view's watch circle on the water.
  const bool planView = view.orthographic && !view.section;
  g.marks.clear();
  if (planView && watchCircle_) {
    WatchCircleLook marksLook;
    marksLook.height_m = static_cast<float>(surface_.amplitude_m) + 0.5f;
    marksLook.lineWidth_m = 2.5f * view.metresPerPixel(ropeMiddle, g.target.height());
    appendWatchCircleMarks(*watchCircle_, model_.anchor_m.x(), model_.anchor_m.y(), marksLook, g.marks);
  }
  const int width = g.target.width(), height = g.target.height();
  const PixelBox regions[] = {
      coveredPixels({&g.system.solids, &g.system.rope, &g.system.glowing, &g.marks, &g.haloData}, view, width, height),
      coveredPixels({&g.surfaceLine}, view, width, height)};
  // The background, scaled up into the picture.
  g.target.bindPicture();
  g.upscale.use();
  g.upscale.set("background", kBackgroundUnit);
  glActiveTexture(GL_TEXTURE0 + kBackgroundUnit);
  glBindTexture(GL_TEXTURE_2D, g.target.backgroundTexture());
  g.screenQuad.draw();
  g.target.beginForeground(regions);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  g.setShared(g.object, view, depth_m, anchor, anchorShadow_m);
  // (mesh, emission, shininess): lit solids; the rope mostly in its map colour; the lamp.
  const std::tuple<GpuMesh&, const MeshData&, float, float> layers[] = {
      {g.solidMesh, g.system.solids, 0.0f, 40.0f}, {g.ropeMesh, g.system.rope, 0.6f, 0.0f},
      {g.glowMesh, g.system.glowing, 1.0f, 0.0f}, {g.lineMesh, g.surfaceLine, 1.0f, 0.0f},
      {g.marksMesh, g.marks, 1.0f, 0.0f}};
  for (const auto& [mesh, data, emission, shininess] : layers) {
    g.object.set("emission", emission);
    g.object.set("shininess", shininess);
    mesh.upload(data);
    mesh.draw();
  }
  if (!g.haloData.indices.empty()) {  // added over the solids, leaving the picture's alpha
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE);
    g.halo.use();
    g.halo.set("clipFromWorld", view.clipFromWorld);
    g.halo.set("haloCentre_m", lantern);
    g.halo.set("haloRadius_m", haloRadius_m);
    g.haloMesh.upload(g.haloData);
    g.haloMesh.draw();
    glDisable(GL_BLEND);
  }

  g.target.endForeground(regions);

  // Overlay, single-sampled: glyphs come anti-aliased from the atlas.
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  HudReadings readings;
  readings.title = title_;
  readings.time_s = frame.time_s;
  readings.waveHeight_m = model_.ocean.waveHeight_m();
  readings.irregularSea = model_.ocean.irregularSea() != nullptr;
  readings.wavePeriod_s = model_.ocean.wavePeriod_s();
  readings.waveDirection_deg =
      bearing_deg(std::cos(model_.ocean.waveDirection_rad()), std::sin(model_.ocean.waveDirection_rad()));
  readings.current_m_s = model_.ocean.current().surfaceSpeed_m_s();
  readings.currentDirection_deg = model_.ocean.current().surfaceDirection_deg();
  readings.topTension_N = frame.topTension_N();
  if (model_.hasSpar && frame.spar) readings.tilt_deg = frame.spar->tilt_deg;
  readings.metresPerPixel = view.orthographic ? view.metresPerPixel(ropeMiddle, g.target.height()) : 0.0;
  readings.northUp = planView;
  if (planView && watchCircle_)
    readings.planLegend = fmt::format("- - watch circle: {:.1f} m from the anchor at most; 95 % within {:.2f} m of the mean +",
                                      watchCircle_->maxDistance_m, watchCircle_->radius95_m);
  g.hud.build(readings, g.overlayBatch);
  g.overlay.use();
  g.overlay.set("viewport_px", Eigen::Vector2f(static_cast<float>(g.target.width()), static_cast<float>(g.target.height())));
  g.overlay.set("fontAtlas", kFontUnit);
  g.hud.bindFont(kFontUnit);
  g.overlayBatch.draw();
  glDisable(GL_BLEND);
  glFlush();
  throwOnGlError("frame drawing");
}

const RgbaImage& FrameRenderer::picture() {
  gpu_->context.makeCurrent();
  gpu_->target.readInto(image_);
  return image_;
}

const RgbaImage& FrameRenderer::render(const Frame& frame) {
  draw(frame);
  return picture();
}

}  // namespace buoysim
