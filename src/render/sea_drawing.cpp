#include "render/sea_drawing.hpp"

#include <algorithm>
#include <cmath>

#include "render/hull_at_sea.hpp"
#include "render/pattern_texture.hpp"
#include "render/procedural_textures.hpp"
#include "render/render_error.hpp"
#include "render/system_mesh.hpp"

namespace buoysim {

namespace {

constexpr int kSeabedTexels = 256;
constexpr int kRippleTexels = 64;
constexpr int kFoamTexels = 512;
// The r.m.s. slope of the wind's ripples, which no field of swell holds: those of a light
// air (Cox and Munk, 1954: slope variance 0.003 + 0.005 U for a wind of U m/s). They give
// the surface its texture, spread the sun's glint into a glitter path and keep the far
// sea's reflections soft.
constexpr float kRippleSlope = 0.06f;
constexpr float kRippleRange = 0.2f;  // the largest slope the ripple texture holds
// The swell's shading slopes are tilted until their r.m.s. reaches this (a slope that reads
// at video resolution), by a factor of at most kMaxSlopeGain: a 1 m swell by some 3.5, a
// storm's steeper sea not at all (its true slopes read), so the two look apart.
constexpr double kReadableSlope = 0.15;
constexpr double kMaxSlopeGain = 6.0;
// The relief fades out where the sea's significant crest (H_s / 2, a regular wave's a)
// stands between kReliefFullPixels and kReliefGonePixels of the background picture above the
// water around it: beyond, its outline would alias into steps.
constexpr double kReliefFullPixels = 6.0;
constexpr double kReliefGonePixels = 2.0;

// The waves' mean heading, weighted by their energy, in world (x, z) = physics (X, Y).
Eigen::Vector2f meanHeading(const SurfaceField& surface) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const SurfaceWave& wave : surface.waves) {
    const Eigen::Vector2d k(wave.kx_rad_m, wave.ky_rad_m);
    if (k.norm() > 0.0) sum += wave.amplitude_m * wave.amplitude_m * k.normalized();
  }
  if (sum.norm() == 0.0) return Eigen::Vector2f::UnitX();
  return sum.normalized().cast<float>();
}

// Twice the r.m.s. elevation, 2 sqrt(sum a^2 / 2): H_s / 2 of an irregular sea, 1.4 a of a
// regular wave (at least a decimetre).
double significantCrest(const SurfaceField& surface) {
  double m0_m2 = 0.0;
  for (const SurfaceWave& wave : surface.waves) m0_m2 += 0.5 * wave.amplitude_m * wave.amplitude_m;
  return std::max(2.0 * std::sqrt(m0_m2), 0.1);
}

}  // namespace

SeaDrawing::SeaDrawing(const SurfaceField& surface, const SystemBounds& bounds, bool relief,
                       const CameraView& referenceView, bool follows, int backgroundHeight)
    : backgroundHeight_(backgroundHeight),
      patch_(surface, bounds),
      waterMesh_(patch_, surface.dominantWavelength_m),
      ripples_(kRippleTexels, kRippleSlope, kRippleRange),
      surfaceTexture_(patch_.size(), GL_RGBA32F, GL_RGBA, GL_FLOAT, GL_CLAMP_TO_EDGE, GL_LINEAR_MIPMAP_LINEAR),
      rippleTexture_(kRippleTexels, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, GL_REPEAT, kPatternFilter),
      foamTexture_(patch_.size(), GL_R8, GL_RED, GL_UNSIGNED_BYTE, GL_CLAMP_TO_EDGE, GL_LINEAR_MIPMAP_LINEAR),
      reliefScale_(relief ? 1.0f : 0.0f),
      slopeGain_(static_cast<float>(
          patch_.resolvedSlopeVariance() > 0.0
              ? std::clamp(kReadableSlope / std::sqrt(patch_.resolvedSlopeVariance()), 1.0, kMaxSlopeGain)
              : kMaxSlopeGain)),
      foamAlong_(meanHeading(surface)),
      significantCrest_m_(significantCrest(surface)),
      mesh_(sizeof(WaterVertex), {{3, 0}}) {
  // The sea's mesh never changes: the shaders lift it to the patch's elevation (and a
  // perspective view's rings move with its eye).
  WaterGrid grid;
  if (referenceView.orthographic) {
    waterMesh_.build(grid);
  } else {
    const Eigen::Vector2d eye(referenceView.eye_m.x(), referenceView.eye_m.z());
    const double side_m = patch_.spacing_m() * (patch_.size() - 1);
    const Eigen::Vector2d far = (eye - patch_.origin_m() - Eigen::Vector2d::Constant(0.5 * side_m)).cwiseAbs() +
                                Eigen::Vector2d::Constant(0.5 * side_m);
    // A follow camera's eye goes where the buoy goes, anywhere over the system.
    const double roam_m = follows ? static_cast<double>(bounds.size_m().norm()) : 0.0;
    rings_.emplace(referenceView, patch_.spacing_m(), far.norm() + roam_m, surface.amplitude_m,
                   follows ? surface.amplitude_m : 0.0, 2.0 * referenceView.tanHalfFovY / backgroundHeight_,
                   reliefReach(referenceView).y());
    rings_->build(grid);
  }
  mesh_.upload(grid.vertices.data(), grid.vertices.size(), grid.indices);
  foamPatternTexture_ = patternTexture(buoysim::foamTexture(kFoamTexels), kFoamTexels);
  seabedTexture_ = patternTexture(buoysim::seabedTexture(kSeabedTexels), kSeabedTexels);
  throwOnGlError("sea set-up");
}

SeaDrawing::~SeaDrawing() {
  glDeleteTextures(1, &seabedTexture_);
  glDeleteTextures(1, &foamPatternTexture_);
}

void SeaDrawing::advance(double t_s, const std::optional<SurfacePatch::Waterline>& waterline) {
  patch_.advance(t_s, waterline);
  surfaceTexture_.upload(patch_.surfaceLevels(), kSurfaceUnit);
  foamTexture_.upload(patch_.foamLevels(), kFoamCoverUnit);
  ripples_.at(t_s, rippleLevels_);
  rippleTexture_.upload(rippleLevels_, kRippleUnit);
  glActiveTexture(GL_TEXTURE0 + kSeabedUnit);
  glBindTexture(GL_TEXTURE_2D, seabedTexture_);
  glActiveTexture(GL_TEXTURE0 + kFoamPatternUnit);
  glBindTexture(GL_TEXTURE_2D, foamPatternTexture_);
}

Eigen::Vector2f SeaDrawing::reliefReach(const CameraView& view) const {
  if (view.orthographic) return {1e9f, 2e9f};
  const double pixel_rad = 2.0 * view.tanHalfFovY / backgroundHeight_;
  return {static_cast<float>(significantCrest_m_ / (kReliefFullPixels * pixel_rad)),
          static_cast<float>(significantCrest_m_ / (kReliefGonePixels * pixel_rad))};
}

bool SeaDrawing::crestsMayHide(const CameraView& view, const Model& model, const Frame& frame) const {
  if (view.orthographic || reliefScale_ == 0.0f) return false;
  const double crest_m = patch_.highestElevation_m(), steepest = 1.25 * patch_.steepestSlope();
  const auto mayHide = [&](const Eigen::Vector3f& point) {
    if (point.y() > crest_m) return false;
    const double across_m = std::hypot(view.eye_m.x() - point.x(), view.eye_m.z() - point.z());
    return view.eye_m.y() - crest_m <= steepest * across_m;
  };
  for (int node = 0; node < frame.nodeCount(); ++node) {
    if (mayHide(nodePosition(frame, node))) return true;
  }
  return mayHide(floatTop(model, frame));
}

void SeaDrawing::setUniforms(const ShaderProgram& program, const CameraView& view) const {
  program.set("surfacePatch", kSurfaceUnit);
  program.set("surfaceUvScale", patch_.uvScale());
  program.set("surfaceUvOffset", patch_.uvOffset());
  program.set("seabedPattern", kSeabedUnit);
  program.set("seabedTile_m", kSeabedTile_m);
  program.set("ripplePattern", kRippleUnit);
  program.set("rippleSlope", kRippleSlope);
  program.set("rippleRange", kRippleRange);
  program.set("rippleTile_m", kRippleTile_m);
  program.set("reliefScale", reliefScale_);
  program.set("reliefReach_m", reliefReach(view));
  program.set("crestTop_m", reliefScale_ * static_cast<float>(patch_.highestElevation_m()) + 0.05f);
  program.set("troughBottom_m", reliefScale_ * static_cast<float>(patch_.lowestElevation_m()) - 0.05f);
  // Central differences round a sharp crest off: some margin.
  program.set("steepestSlope", reliefScale_ * 1.25f * static_cast<float>(patch_.steepestSlope()));
  program.set("slopeGain", slopeGain_);
  program.set("unresolvedVariance", static_cast<float>(patch_.unresolvedSlopeVariance()));
  program.set("foamCover", kFoamCoverUnit);
  program.set("foamPattern", kFoamPatternUnit);
  program.set("foamTile_m", kFoamTile_m);
  program.set("foamAlong", foamAlong_);
}

void SeaDrawing::drawSurface(const ShaderProgram& water, const CameraView& view) const {
  water.set("meshOrigin", rings_ ? Eigen::Vector2f(view.eye_m.x(), view.eye_m.z()) : Eigen::Vector2f::Zero());
  water.set("farMeanSquare", patch_.surfaceLevels().back()[3]);
  mesh_.draw();
}

}  // namespace buoysim
