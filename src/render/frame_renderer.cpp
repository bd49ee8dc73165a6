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
#include "render/hull_at_sea.hpp"
#include "render/lantern_halo.hpp"
#include "render/render_error.hpp"
#include "render/render_target.hpp"
#include "render/sea_drawing.hpp"
#include "render/shader_locator.hpp"
#include "render/shader_program.hpp"
#include "render/skyline_smoothing.hpp"
#include "render/spar_mesh.hpp"
#include "render/system_mesh.hpp"
#include "render/watch_circle_marks.hpp"

namespace buoysim {

namespace {

// Texture units: 0 the font atlas, 4 the background picture; the sea's take 1 to 3, 5 and 6
// (SeaDrawing).
constexpr int kFontUnit = 0;
constexpr int kBackgroundUnit = 4;
// The sky and the sea are drawn at this fraction of the picture's size and scaled up: their
// per-fragment optics are most of llvmpipe's work, and they vary smoothly.
constexpr double kBackgroundScale = 0.4;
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
// A perspective eye stays this far above the sea: a follow camera above the sea under it
// (low over a storm it would dip into a passing crest), a fixed one above the highest crest
// (automatic framing at a low elevation can put it under the mean level).
constexpr double kEyeClearance_m = 1.0;
// The foam ring round a heaving hull: its strength at rest, and the speed of the hull
// through the surface (its heave less the water's rise) that whips it up fully.
constexpr double kHullFoamAtRest = 0.25;
constexpr double kHullFoamSpeed_m_s = 1.2;
// The objects' test of crests between them and the eye samples the sea this often (texels).
constexpr double kMarchTexels = 0.5;
// A crest's line across the hull is drawn through the vertices of this many bands up its
// side (object.vert decides what is hidden per vertex), when a crest may hide it.
constexpr int kHullRows = 16;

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

struct SkyVertex {
  float ndc[2];
  float direction[3];
};

// Metres a pixel of a picture `height_px` tall spans facing the eye: x * distance + y.
Eigen::Vector2f pixelFootprint(const CameraView& view, int height_px) {
  const auto height = static_cast<float>(height_px);
  return view.orthographic ? Eigen::Vector2f(0.0f, 2.0f * view.orthoHalfHeight_m / height)
                           : Eigen::Vector2f(2.0f * view.tanHalfFovY / height, 0.0f);
}

// The waves' heading weighted by their energy (a^2), as world (x, z); +x for a calm sea.
float hullFoamStrength(double speed_m_s) {
  return static_cast<float>(std::clamp(kHullFoamAtRest + std::abs(speed_m_s) / kHullFoamSpeed_m_s, 0.0, 1.0));
}

}  // namespace

int evenPixels(int pixels) { return std::max(16, pixels - pixels % 2); }

struct FrameRenderer::Gpu {
  Gpu(const RenderSettings& settings, const SystemBounds& bounds, const SurfaceField& surface, const TensionScale& scale,
      const RendererOptions& options, double followSize_m, const Eigen::Vector3f& referenceTarget)
      : shaderDirectory(findShaderDirectory(options.shaderDirectory)),
        sky(shaderDirectory, "sky.vert", "sky.frag"),
        water(shaderDirectory, "water.vert", "water.frag"),
        foamingWater(shaderDirectory, "water.vert", "water.frag", {"WHITECAPS"}),
        section(shaderDirectory, "scene.vert", "section.frag"),
        object(shaderDirectory, "object.vert", "object.frag"),
        hiddenObject(shaderDirectory, "object.vert", "object.frag", {"CREST_MARCH"}),
        overlay(shaderDirectory, "overlay.vert", "overlay.frag"),
        halo(shaderDirectory, "halo.vert", "halo.frag"),
        upscale(shaderDirectory, "upscale.vert", "upscale.frag"),
        target(evenPixels(settings.width_px), evenPixels(settings.height_px),
               std::min(settings.msaa, context.maxSamples()), kBackgroundScale),
        skylineSmoothing(shaderDirectory),
        skyMesh(sizeof(SkyVertex), {{2, offsetof(SkyVertex, ndc)}, {3, offsetof(SkyVertex, direction)}}),
        screenQuad(2 * sizeof(float), {{2, 0}}),
        sectionMesh(GpuMesh::forMeshVertices()),
        solidMesh(GpuMesh::forMeshVertices()),
        ropeMesh(GpuMesh::forMeshVertices()),
        glowMesh(GpuMesh::forMeshVertices()),
        lineMesh(GpuMesh::forMeshVertices()),
        marksMesh(GpuMesh::forMeshVertices()),
        haloMesh(GpuMesh::forMeshVertices()),
        hud(target.width(), target.height(), scale, options.fontDirectory),
        rig(settings.camera, bounds, target.width(), target.height(), followSize_m),
        sea(surface, bounds, settings.seaRelief, rig.viewAt(referenceTarget),
            settings.camera.preset == ViewPreset::Follow, target.backgroundHeight()) {
    const float corners[] = {-1.0f, -1.0f, 1.0f, -1.0f, 1.0f, 1.0f, -1.0f, 1.0f};
    const std::uint32_t quad[] = {0, 1, 2, 0, 2, 3};
    screenQuad.upload(corners, 4, quad);
    throwOnGlError("renderer set-up");
  }
  // The members' GL objects are deleted after this body, in this context.
  ~Gpu() { context.makeCurrent(); }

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
                 float anchorShadow_m, const Eigen::Vector4f& hullFoam) const {
    program.use();
    program.set("clipFromWorld", view.clipFromWorld);
    program.set("eyePosition_m", view.eye_m);
    program.set("viewForward", view.forward);
    program.set("orthographic", view.orthographic ? 1 : 0);
    program.set("sideView", view.section ? 1 : 0);
    program.set("sunDirection", kSunDirection);
    program.set("depth_m", static_cast<float>(depth_m));
    program.set("anchorPosition_m", anchor_m);
    program.set("anchorShadow_m", anchorShadow_m);
    program.set("hullFoam", hullFoam);
    sea.setUniforms(program, view);
  }

  GlContext context;  // first: everything below needs it current
  std::filesystem::path shaderDirectory;
  // The variants: foamingWater when the sea breaks somewhere, hiddenObject when a crest may
  // hide part of the system (the work of each is left out of the others: shader_program.hpp).
  ShaderProgram sky, water, foamingWater, section, object, hiddenObject, overlay, halo, upscale;
  RenderTarget target;
  SkylineSmoothing skylineSmoothing;
  GpuMesh skyMesh, screenQuad, sectionMesh, solidMesh, ropeMesh, glowMesh, lineMesh, marksMesh, haloMesh;
  OverlayBatch overlayBatch;
  HudOverlay hud;
  CameraRig rig;
  SeaDrawing sea;
  // Scratch, reused every frame.
  MeshData sectionData, surfaceLine, marks, haloData;
  SystemMeshes system;
};

FrameRenderer::FrameRenderer(const Model& model, const RenderSettings& settings, const std::string& title,
                             const Frame& reference, const RendererOptions& options)
    : model_(model),
      title_(title),
      surface_(options.surface ? *options.surface : oceanSurface(model.ocean)),
      watchCircle_(options.watchCircle),
      fairleadTop_(options.fairleadTop),
      follows_(settings.camera.preset == ViewPreset::Follow) {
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
  gpu_ = std::make_unique<Gpu>(settings, bounds_, surface_, scale_, options, followSize_m(model, reference, surface_),
                               followTarget(reference));
  image_ = RgbaImage(gpu_->target.width(), gpu_->target.height());
}

FrameRenderer::~FrameRenderer() = default;

int FrameRenderer::width() const { return gpu_->target.width(); }
int FrameRenderer::height() const { return gpu_->target.height(); }
int FrameRenderer::samples() const { return gpu_->target.samples(); }
const PixelRect& FrameRenderer::colourBar() const { return gpu_->hud.colourBar(); }

Eigen::Vector3f FrameRenderer::followTarget(const Frame& frame) const {
  if (model_.hasSpar && !fairleadTop_)
    return sparWaterlinePoint(model_.spar, sparPlacement(model_.spar, frame), surface_, frame.time_s);
  return buoyCentre(model_, frame);
}

CameraView FrameRenderer::viewOf(const Frame& frame) const {
  const CameraView view = gpu_->rig.viewAt(followTarget(frame));
  if (view.orthographic) return view;
  // The sea under the eye, in the simulation's reading (the drawn one stays within a few
  // decimetres of it: lagrangian_surface.hpp).
  const double below_m = follows_ ? surface_.elevation_m(view.eye_m.x(), view.eye_m.z(), frame.time_s)
                                  : surface_.amplitude_m;
  return gpu_->rig.raised(view, static_cast<float>(below_m + kEyeClearance_m));
}

void FrameRenderer::draw(const Frame& frame) {
  Gpu& g = *gpu_;
  g.context.makeCurrent();
  const CameraView view = viewOf(frame);
  const double depth_m = model_.ocean.depth_m();

  // The buoy's waterline: the drawn sea holds it on the simulated elevation, and churns a
  // ring of foam round it as fast as the hull moves through the surface.
  std::optional<SurfacePatch::Waterline> waterline;
  Eigen::Vector4f hullFoam = Eigen::Vector4f::Zero();
  if (!fairleadTop_ && frame.nodeCount() > 0) {
    const HullWaterline cut = hullWaterline(model_, frame, surface_);
    const double x_m = cut.point.x_m, y_m = cut.point.y_m;
    waterline = cut.point;
    constexpr double kDt_s = 0.05;
    const double surfaceRise_m_s =
        (surface_.elevation_m(x_m, y_m, frame.time_s + kDt_s) - surface_.elevation_m(x_m, y_m, frame.time_s - kDt_s)) /
        (2.0 * kDt_s);
    const double hullRise_m_s = frame.nodeVelocityZ_m_s.empty() ? surfaceRise_m_s : cut.hullRise_m_s;
    hullFoam = {static_cast<float>(x_m), static_cast<float>(y_m), static_cast<float>(cut.radius_m),
                hullFoamStrength(hullRise_m_s - surfaceRise_m_s)};
  }
  g.sea.advance(frame.time_s, waterline);

  // The system's meshes first: the seabed's anchor shadow follows the drawn anchor.
  const Eigen::Vector3f ropeMiddle = nodePosition(frame, frame.nodeCount() / 2);
  SystemLook look =
      systemLookFor(model_, view.metresPerPixel(ropeMiddle, g.target.height()), g.target.height(), frame.time_s);
  look.fairleadTop = fairleadTop_;
  const bool crestsMayHide = g.sea.crestsMayHide(view, model_, frame);
  look.hullRows = crestsMayHide ? kHullRows : 1;
  buildSystemMeshes(model_, frame, scale_, look, g.system);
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
    g.setShared(g.sky, view, depth_m, anchor, anchorShadow_m, hullFoam);
    g.skyMesh.draw();
  }

  // The sea: the lit surface over the seabed, or the side view's section through it. It
  // writes no depth: submerged objects, drawn next, apply the water's optics themselves.
  if (view.section) {
    const float halfWidth_m = view.orthoHalfHeight_m * view.aspect * 1.05f;
    const float lowest_m = view.eye_m.y() - 1.05f * view.orthoHalfHeight_m;
    g.sea.waterMesh().buildSection(depth_m, view.eye_m.x() - halfWidth_m, view.eye_m.x() + halfWidth_m, lowest_m, -100.0f,
                             g.sectionData);
    g.setShared(g.section, view, depth_m, anchor, anchorShadow_m, hullFoam);
    g.sectionMesh.upload(g.sectionData);
    g.sectionMesh.draw();
  } else {
    const ShaderProgram& water = g.sea.patch().foaming() ? g.foamingWater : g.water;
    g.setShared(water, view, depth_m, anchor, anchorShadow_m, hullFoam);
    water.set("pixelFootprint", pixelFootprint(view, g.target.backgroundHeight()));
    // Nearer crests hide the water behind them; the horizon's ring lies beyond the far
    // plane, clamped onto it.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_DEPTH_CLAMP);
    g.sea.drawSurface(water, view);
    glDisable(GL_DEPTH_CLAMP);
    glDisable(GL_DEPTH_TEST);
  }

  // Foreground, anti-aliased: buoy, rope, clump, anchor (and the side view's water line).
  g.surfaceLine.clear();
  if (view.section) {
    const float halfWidth_m = view.orthoHalfHeight_m * view.aspect * 1.05f;
    const float lineThickness_m = 2.0f * view.metresPerPixel(ropeMiddle, g.target.height());
    g.sea.waterMesh().appendSurfaceLine(view.eye_m.x() - halfWidth_m, view.eye_m.x() + halfWidth_m, lineThickness_m, -2.0f,
                                  kSurfaceLine, g.surfaceLine);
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
  // The background, scaled up into the picture; where the sea's outline stands against the
  // sky, from its copy with the edges smoothed (skyline_band.hpp).
  smoothedRows_ = skylineRows(view, g.sea.patch(), 4.0f / static_cast<float>(g.target.backgroundHeight()));
  const NdcRows& skyline = smoothedRows_;
  if (!skyline.empty()) g.skylineSmoothing.smooth(g.target, skyline, kBackgroundUnit);
  g.target.bindPicture();
  g.upscale.use();
  g.upscale.set("background", kBackgroundUnit);
  glActiveTexture(GL_TEXTURE0 + kBackgroundUnit);
  glBindTexture(GL_TEXTURE_2D, g.target.backgroundTexture());
  g.screenQuad.draw();
  if (!skyline.empty()) g.skylineSmoothing.drawRows(g.target, skyline, kBackgroundUnit);
  g.target.beginForeground(regions);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  const ShaderProgram& object = crestsMayHide ? g.hiddenObject : g.object;
  g.setShared(object, view, depth_m, anchor, anchorShadow_m, hullFoam);
  object.set("marchStep_m", static_cast<float>(kMarchTexels * g.sea.patch().spacing_m()));
  // (mesh, emission, shininess): lit solids; the rope mostly in its map colour; the lamp.
  const std::tuple<GpuMesh&, const MeshData&, float, float> layers[] = {
      {g.solidMesh, g.system.solids, 0.0f, 40.0f}, {g.ropeMesh, g.system.rope, 0.6f, 0.0f},
      {g.glowMesh, g.system.glowing, 1.0f, 0.0f}, {g.lineMesh, g.surfaceLine, 1.0f, 0.0f},
      {g.marksMesh, g.marks, 1.0f, 0.0f}};
  for (const auto& [mesh, data, emission, shininess] : layers) {
    object.set("emission", emission);
    object.set("shininess", shininess);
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
  if (model_.wind.blows()) {
    readings.wind_m_s = model_.wind.referenceSpeed_m_s();
    readings.windHeight_m = model_.wind.growsWithHeight() ? model_.wind.referenceHeight_m() : 0.0;
    readings.windDirection_deg = model_.wind.direction_deg();
  }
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
