#include "render/camera.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace buoysim {

namespace {

// The free part of the picture, in NDC, inside which automatic framing puts the system:
// the title and readouts take the top, the colour bar the right edge.
constexpr float kFreeLeft = -0.92f, kFreeRight = 0.74f, kFreeBottom = -0.92f, kFreeTop = 0.62f;
constexpr float kNear_m = 0.5f;
constexpr float kFar_m = 60000.0f;  // the water mesh reaches towards the horizon

float radians(double degrees) { return static_cast<float>(degrees * std::numbers::pi / 180.0); }

Eigen::Matrix4f lookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& forward, const Eigen::Vector3f& right,
                       const Eigen::Vector3f& up) {
  Eigen::Matrix4f viewFromWorld = Eigen::Matrix4f::Identity();
  viewFromWorld.block<1, 3>(0, 0) = right.transpose();
  viewFromWorld.block<1, 3>(1, 0) = up.transpose();
  viewFromWorld.block<1, 3>(2, 0) = -forward.transpose();
  viewFromWorld(0, 3) = -right.dot(eye);
  viewFromWorld(1, 3) = -up.dot(eye);
  viewFromWorld(2, 3) = forward.dot(eye);
  return viewFromWorld;
}

Eigen::Matrix4f perspective(float tanHalfFovY, float aspect, float near, float far) {
  Eigen::Matrix4f clipFromView = Eigen::Matrix4f::Zero();
  clipFromView(0, 0) = 1.0f / (aspect * tanHalfFovY);
  clipFromView(1, 1) = 1.0f / tanHalfFovY;
  clipFromView(2, 2) = -(far + near) / (far - near);
  clipFromView(2, 3) = -2.0f * far * near / (far - near);
  clipFromView(3, 2) = -1.0f;
  return clipFromView;
}

Eigen::Matrix4f orthographic(float halfWidth, float halfHeight, float near, float far) {
  Eigen::Matrix4f clipFromView = Eigen::Matrix4f::Identity();
  clipFromView(0, 0) = 1.0f / halfWidth;
  clipFromView(1, 1) = 1.0f / halfHeight;
  clipFromView(2, 2) = -2.0f / (far - near);
  clipFromView(2, 3) = -(far + near) / (far - near);
  return clipFromView;
}

}  // namespace

Eigen::Vector2f CameraView::toNdc(const Eigen::Vector3f& world_m) const {
  const Eigen::Vector4f clip = clipFromWorld * world_m.homogeneous();
  return clip.head<2>() / clip.w();
}

Eigen::Vector2f CameraView::toPixel(const Eigen::Vector3f& world_m, int width_px, int height_px) const {
  const Eigen::Vector2f ndc = toNdc(world_m);
  return {0.5f * (ndc.x() + 1.0f) * static_cast<float>(width_px), 0.5f * (1.0f - ndc.y()) * static_cast<float>(height_px)};
}

float CameraView::metresPerPixel(const Eigen::Vector3f& world_m, int height_px) const {
  const float halfHeight_m = orthographic ? orthoHalfHeight_m : (world_m - eye_m).dot(forward) * tanHalfFovY;
  return 2.0f * std::max(halfHeight_m, 1e-3f) / static_cast<float>(height_px);
}

float CameraView::horizonNdcY() const {
  if (section) return toNdc(Eigen::Vector3f(eye_m.x(), 0.0f, 0.0f)).y();
  if (orthographic) return 2.0f;  // looking straight down: sea everywhere
  // The vanishing line of horizontal directions: the forward direction made level.
  Eigen::Vector3f level(forward.x(), 0.0f, forward.z());
  if (level.squaredNorm() < 1e-8f) return forward.y() < 0.0f ? 1.0f : -1.0f;
  const Eigen::Vector4f clip = clipFromWorld * Eigen::Vector4f(level.x(), 0.0f, level.z(), 0.0f);
  return clip.y() / clip.w();
}

Eigen::Vector3f CameraView::skyDirection(float ndcX, float ndcY) const {
  if (section) {
    const float elevation = std::clamp(0.9f * (ndcY - horizonNdcY()), 0.0f, 1.5f);
    return (forward * std::cos(elevation) + up * std::sin(elevation)).normalized();
  }
  return (forward + right * (ndcX * tanHalfFovY * aspect) + up * (ndcY * tanHalfFovY)).normalized();
}

CameraRig::CameraRig(const CameraSettings& def, const SystemBounds& bounds, int width_px, int height_px,
                     double buoyHeight_m)
    : def_(def),
      bounds_(bounds),
      aspect_(static_cast<float>(width_px) / static_cast<float>(height_px)),
      buoyHeight_m_(buoyHeight_m) {
  target_m_ = bounds.centre_m();
  if (!def.autoTarget) target_m_ = {static_cast<float>(def.targetX_m), static_cast<float>(-def.targetZ_down_m), 0.0f};
  distance_m_ = def.distance_m > 0.0 ? def.distance_m : static_cast<double>(bounds.size_m().norm());
  if (def.preset == ViewPreset::Perspective && def.distance_m <= 0.0) frameAutomatically();
}

CameraView CameraRig::orbit(const Eigen::Vector3f& target_m, double distance_m) const {
  const float azimuth = radians(def_.azimuth_deg);
  const float elevation = radians(def_.elevation_deg);
  // Azimuth 0 looks along -z, the paper's side view with X to the right; positive azimuth
  // swings the camera towards +X (counter-clockwise seen from above).
  const Eigen::Vector3f towardsEye(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                                   std::cos(elevation) * std::cos(azimuth));
  return lookingAt(target_m + static_cast<float>(distance_m) * towardsEye, target_m);
}

CameraView CameraRig::lookingAt(const Eigen::Vector3f& eye_m, const Eigen::Vector3f& target_m) const {
  CameraView view;
  view.eye_m = eye_m;
  view.target_m = target_m;
  view.forward = (target_m - eye_m).normalized();
  const Eigen::Vector3f level = view.forward.cross(Eigen::Vector3f::UnitY());
  // Looking straight down, the picture's right is the orbit's: towards its azimuth's +x.
  const float azimuth = radians(def_.azimuth_deg);
  view.right = level.norm() > 1e-6f ? level.normalized() : Eigen::Vector3f(std::cos(azimuth), 0.0f, -std::sin(azimuth));
  view.up = view.right.cross(view.forward);
  view.tanHalfFovY = std::tan(0.5f * radians(def_.fov_deg));
  view.aspect = aspect_;
  view.clipFromWorld = perspective(view.tanHalfFovY, aspect_, kNear_m, kFar_m) *
                       lookAt(view.eye_m, view.forward, view.right, view.up);
  return view;
}

CameraView CameraRig::raised(const CameraView& view, float eyeHeight_m) const {
  if (view.orthographic || view.eye_m.y() >= eyeHeight_m) return view;
  return lookingAt({view.eye_m.x(), eyeHeight_m, view.eye_m.z()}, view.target_m);
}

CameraView CameraRig::orthographicView(const Eigen::Vector3f& forward, const Eigen::Vector3f& right,
                                        const Eigen::Vector3f& up) const {
  const float freeWidth = 0.5f * (kFreeRight - kFreeLeft), freeHeight = 0.5f * (kFreeTop - kFreeBottom);
  const Eigen::Vector3f size = bounds_.size_m();
  const float halfHeight = std::max({0.5f * size.dot(up.cwiseAbs()) / freeHeight,
                                     0.5f * size.dot(right.cwiseAbs()) / (freeWidth * aspect_), 1.0f});
  const float halfWidth = halfHeight * aspect_;
  // Shift the centre so the system's centre lands at the centre of the free region.
  const Eigen::Vector3f lookAtCentre = bounds_.centre_m() - right * (0.5f * (kFreeLeft + kFreeRight) * halfWidth) -
                                       up * (0.5f * (kFreeBottom + kFreeTop) * halfHeight);
  // The eye stands off well outside the box, so that nothing drawn lies behind it.
  const float standOff_m = 1000.0f + size.norm();
  CameraView view;
  view.orthographic = true;
  view.aspect = aspect_;
  view.orthoHalfHeight_m = halfHeight;
  view.forward = forward;
  view.right = right;
  view.up = up;
  view.eye_m = lookAtCentre - standOff_m * forward;
  view.clipFromWorld = orthographic(halfWidth, halfHeight, 1.0f, 2.0f * standOff_m) *
                       lookAt(view.eye_m, view.forward, view.right, view.up);
  return view;
}

void CameraRig::frameAutomatically() {
  // For a fixed view direction, a point lies inside the free region's left edge when
  // right.(p - eye) >= kFreeLeft tanX forward.(p - eye): a half-space in the eye's position,
  // and likewise for the other edges. The tightest eye puts each edge's plane on its
  // outermost point; the pair (left, right) fixes the eye's right and forward coordinates,
  // (bottom, top) its up and forward ones, and the one further back binds.
  const CameraView view = orbit(target_m_, distance_m_);
  const float tanX = view.tanHalfFovY * aspect_, tanY = view.tanHalfFovY;
  const auto tightest = [this](const Eigen::Vector3f& normal) {
    float closest = std::numeric_limits<float>::max();
    for (const Eigen::Vector3f& point : bounds_.points_m) closest = std::min(closest, normal.dot(point));
    return closest;
  };
  const float left = tightest(view.right - kFreeLeft * tanX * view.forward);
  const float right = tightest(kFreeRight * tanX * view.forward - view.right);
  const float bottom = tightest(view.up - kFreeBottom * tanY * view.forward);
  const float top = tightest(kFreeTop * tanY * view.forward - view.up);
  float nearest = std::numeric_limits<float>::max();
  for (const Eigen::Vector3f& point : bounds_.points_m) nearest = std::min(nearest, view.forward.dot(point));
  const float eyeForward = std::min({(left + right) / ((kFreeRight - kFreeLeft) * tanX),
                                     (bottom + top) / ((kFreeTop - kFreeBottom) * tanY), nearest - 2.0f * kNear_m});
  // Centred between its two planes along the axis that does not bind.
  const float eyeRight = 0.5f * ((left + kFreeLeft * tanX * eyeForward) + (kFreeRight * tanX * eyeForward - right));
  const float eyeUp = 0.5f * ((bottom + kFreeBottom * tanY * eyeForward) + (kFreeTop * tanY * eyeForward - top));
  const Eigen::Vector3f eye = eyeRight * view.right + eyeUp * view.up + eyeForward * view.forward;
  distance_m_ = std::max(static_cast<double>(view.forward.dot(bounds_.centre_m()) - eyeForward), 1.0);
  target_m_ = eye + static_cast<float>(distance_m_) * view.forward;
}

CameraView CameraRig::viewAt(const Eigen::Vector3f& buoyCentre_m) const {
  switch (def_.preset) {
    case ViewPreset::Side: {
      // Seen from the east (+z), X to the right: the paper's X-Z plane.
      CameraView view = orthographicView(-Eigen::Vector3f::UnitZ(), Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitY());
      view.section = true;
      return view;
    }
    case ViewPreset::Top:
      // Straight down, north (+x) up the picture and east (+z) to the right.
      return orthographicView(-Eigen::Vector3f::UnitY(), Eigen::Vector3f::UnitZ(), Eigen::Vector3f::UnitX());
    case ViewPreset::Follow: {
      const double distance_m = def_.distance_m > 0.0 ? def_.distance_m : 8.0 * buoyHeight_m_ + 12.0;
      return orbit(buoyCentre_m, distance_m);
    }
    case ViewPreset::Perspective:
      break;
  }
  return orbit(target_m_, distance_m_);
}

}  // namespace buoysim
