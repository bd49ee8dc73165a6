#include "render/camera.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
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

std::array<Eigen::Vector3f, 8> corners(const SystemBounds& b) {
  // The line lies in the x-y plane; the across-axis depth stands for the buoy's width.
  const auto x0 = static_cast<float>(b.xMin_m), x1 = static_cast<float>(b.xMax_m);
  const auto y0 = static_cast<float>(b.yMin_m), y1 = static_cast<float>(b.yMax_m);
  const float z = 0.05f * (x1 - x0 + y1 - y0);
  return {{{x0, y0, -z}, {x1, y0, -z}, {x0, y1, -z}, {x1, y1, -z}, {x0, y0, z}, {x1, y0, z}, {x0, y1, z}, {x1, y1, z}}};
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
  if (orthographic) return toNdc(Eigen::Vector3f(eye_m.x(), 0.0f, 0.0f)).y();
  // The vanishing line of horizontal directions: the forward direction made level.
  Eigen::Vector3f level(forward.x(), 0.0f, forward.z());
  if (level.squaredNorm() < 1e-8f) return forward.y() < 0.0f ? 1.0f : -1.0f;
  const Eigen::Vector4f clip = clipFromWorld * Eigen::Vector4f(level.x(), 0.0f, level.z(), 0.0f);
  return clip.y() / clip.w();
}

Eigen::Vector3f CameraView::skyDirection(float ndcX, float ndcY) const {
  if (orthographic) {
    const float elevation = std::clamp(0.9f * (ndcY - horizonNdcY()), 0.0f, 1.5f);
    return (forward * std::cos(elevation) + up * std::sin(elevation)).normalized();
  }
  return (forward + right * (ndcX * tanHalfFovY * aspect) + up * (ndcY * tanHalfFovY)).normalized();
}

CameraRig::CameraRig(const CameraDef& def, const SystemBounds& bounds, int width_px, int height_px,
                     double buoyHeight_m)
    : def_(def),
      bounds_(bounds),
      aspect_(static_cast<float>(width_px) / static_cast<float>(height_px)),
      buoyHeight_m_(buoyHeight_m) {
  target_m_ = {static_cast<float>(0.5 * (bounds.xMin_m + bounds.xMax_m)),
               static_cast<float>(0.5 * (bounds.yMin_m + bounds.yMax_m)), 0.0f};
  if (!def.auto_target) target_m_ = {static_cast<float>(def.target_x_m), static_cast<float>(-def.target_z_m), 0.0f};
  const double diagonal_m = std::hypot(bounds.xMax_m - bounds.xMin_m, bounds.yMax_m - bounds.yMin_m);
  distance_m_ = def.distance_m > 0.0 ? def.distance_m : diagonal_m;
  if (def.preset == CameraPreset::Perspective && def.distance_m <= 0.0) frameAutomatically();
}

CameraView CameraRig::orbit(const Eigen::Vector3f& target_m, double distance_m) const {
  const float azimuth = radians(def_.azimuth_deg);
  const float elevation = radians(def_.elevation_deg);
  // Azimuth 0 looks along -z, the paper's side view with X to the right; positive azimuth
  // swings the camera towards +X (counter-clockwise seen from above).
  const Eigen::Vector3f towardsEye(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                                   std::cos(elevation) * std::cos(azimuth));
  CameraView view;
  view.eye_m = target_m + static_cast<float>(distance_m) * towardsEye;
  view.forward = -towardsEye;
  view.right = view.forward.cross(Eigen::Vector3f::UnitY()).normalized();
  view.up = view.right.cross(view.forward);
  view.tanHalfFovY = std::tan(0.5f * radians(def_.fov_deg));
  view.aspect = aspect_;
  view.clipFromWorld = perspective(view.tanHalfFovY, aspect_, kNear_m, kFar_m) *
                       lookAt(view.eye_m, view.forward, view.right, view.up);
  return view;
}

CameraView CameraRig::sideView() const {
  const float freeWidth = 0.5f * (kFreeRight - kFreeLeft), freeHeight = 0.5f * (kFreeTop - kFreeBottom);
  const auto width_m = static_cast<float>(bounds_.xMax_m - bounds_.xMin_m);
  const auto height_m = static_cast<float>(bounds_.yMax_m - bounds_.yMin_m);
  const float halfHeight = std::max(0.5f * height_m / freeHeight, 0.5f * width_m / (freeWidth * aspect_));
  const float halfWidth = halfHeight * aspect_;
  // Shift the centre so the system's centre lands at the centre of the free region.
  const Eigen::Vector3f centre(static_cast<float>(0.5 * (bounds_.xMin_m + bounds_.xMax_m)),
                               static_cast<float>(0.5 * (bounds_.yMin_m + bounds_.yMax_m)), 0.0f);
  const Eigen::Vector3f lookAtCentre = centre - Eigen::Vector3f(0.5f * (kFreeLeft + kFreeRight) * halfWidth,
                                                                0.5f * (kFreeBottom + kFreeTop) * halfHeight, 0.0f);
  CameraView view;
  view.orthographic = true;
  view.aspect = aspect_;
  view.orthoHalfHeight_m = halfHeight;
  const float standOff_m = 1000.0f;
  view.eye_m = lookAtCentre + Eigen::Vector3f(0.0f, 0.0f, standOff_m);
  view.clipFromWorld = orthographic(halfWidth, halfHeight, 1.0f, 2.0f * standOff_m) *
                       lookAt(view.eye_m, view.forward, view.right, view.up);
  return view;
}

void CameraRig::frameAutomatically() {
  const auto box = corners(bounds_);
  for (int iteration = 0; iteration < 30; ++iteration) {
    const CameraView view = orbit(target_m_, distance_m_);
    Eigen::Vector2f low(1e9f, 1e9f), high(-1e9f, -1e9f);
    for (const auto& corner : box) {
      const Eigen::Vector2f ndc = view.toNdc(corner);
      low = low.cwiseMin(ndc);
      high = high.cwiseMax(ndc);
    }
    const Eigen::Vector2f centre = 0.5f * (low + high);
    const Eigen::Vector2f wanted(0.5f * (kFreeLeft + kFreeRight), 0.5f * (kFreeBottom + kFreeTop));
    const float fill = std::max((high.x() - low.x()) / (kFreeRight - kFreeLeft),
                                (high.y() - low.y()) / (kFreeTop - kFreeBottom));
    // Move the target so the picture's centre slides onto the free region's centre, then
    // scale the distance (the projected size goes about as 1 / distance).
    const float halfHeightAtTarget_m = static_cast<float>(distance_m_) * view.tanHalfFovY;
    target_m_ += view.right * ((centre.x() - wanted.x()) * halfHeightAtTarget_m * aspect_) +
                 view.up * ((centre.y() - wanted.y()) * halfHeightAtTarget_m);
    distance_m_ *= std::clamp(static_cast<double>(fill), 0.5, 2.0);
  }
}

CameraView CameraRig::viewAt(const Eigen::Vector3f& buoyCentre_m) const {
  switch (def_.preset) {
    case CameraPreset::Side:
      return sideView();
    case CameraPreset::Follow: {
      const double distance_m = def_.distance_m > 0.0 ? def_.distance_m : 8.0 * buoyHeight_m_ + 12.0;
      return orbit(buoyCentre_m, distance_m);
    }
    case CameraPreset::Perspective:
      break;
  }
  return orbit(target_m_, distance_m_);
}

}  // namespace buoysim
