// Camera presets: automatic framing keeps the whole system in the picture, and the side
// view is the paper's X-Z plane (X to the right, depth downwards).
#include <gtest/gtest.h>

#include "render/camera.hpp"
#include "render/frame_renderer.hpp"
#include "render_fixtures.hpp"

namespace buoysim {
namespace {

SystemBounds paperBounds() { return {-2.0, 60.0, -61.0, 6.5}; }

std::vector<Eigen::Vector3f> boundsCorners(const SystemBounds& b) {
  std::vector<Eigen::Vector3f> corners;
  for (const double x : {b.xMin_m, b.xMax_m}) {
    for (const double y : {b.yMin_m, b.yMax_m}) corners.emplace_back(static_cast<float>(x), static_cast<float>(y), 0.0f);
  }
  return corners;
}

TEST(Camera, AutomaticPerspectiveFramingShowsTheWholeSystem) {
  for (const double azimuth : {-60.0, 0.0, 45.0}) {
    CameraDef def;
    def.azimuth_deg = azimuth;
    const CameraRig rig(def, paperBounds(), 1280, 720, 4.0);
    const CameraView view = rig.viewAt(Eigen::Vector3f::Zero());
    float widest = 0.0f;
    for (const auto& corner : boundsCorners(paperBounds())) {
      const Eigen::Vector2f ndc = view.toNdc(corner);
      EXPECT_LT(ndc.cwiseAbs().maxCoeff(), 0.95f) << "azimuth " << azimuth;
      widest = std::max(widest, ndc.cwiseAbs().maxCoeff());
    }
    EXPECT_GT(widest, 0.5f) << "the system should fill the picture, azimuth " << azimuth;
    EXPECT_GT(view.eye_m.y(), 0.0f) << "the default camera looks from above the sea";
  }
}

TEST(Camera, SideViewIsTheXZPlaneWithXRightAndDepthDown) {
  CameraDef def;
  def.preset = CameraPreset::Side;
  const CameraRig rig(def, paperBounds(), 1280, 720, 4.0);
  const CameraView view = rig.viewAt(Eigen::Vector3f::Zero());
  EXPECT_TRUE(view.orthographic);
  const Eigen::Vector2f anchor = view.toPixel({0.0f, -60.0f, 0.0f}, 1280, 720);
  const Eigen::Vector2f buoy = view.toPixel({55.0f, 0.0f, 0.0f}, 1280, 720);
  EXPECT_GT(buoy.x(), anchor.x());
  EXPECT_LT(buoy.y(), anchor.y());
  // Orthographic: a metre is the same number of pixels everywhere, equal in x and y.
  const Eigen::Vector2f right = view.toPixel({56.0f, 0.0f, 0.0f}, 1280, 720);
  const Eigen::Vector2f up = view.toPixel({55.0f, 1.0f, 0.0f}, 1280, 720);
  EXPECT_NEAR(right.x() - buoy.x(), buoy.y() - up.y(), 1e-3f);
  for (const auto& corner : boundsCorners(paperBounds())) EXPECT_LT(view.toNdc(corner).cwiseAbs().maxCoeff(), 0.95f);
}

TEST(Camera, FollowPresetKeepsTheBuoyInTheMiddle) {
  CameraDef def;
  def.preset = CameraPreset::Follow;
  const CameraRig rig(def, paperBounds(), 1280, 720, 4.0);
  for (const float x : {10.0f, 55.0f}) {
    const Eigen::Vector3f buoy(x, 1.5f, 0.0f);
    EXPECT_LT(rig.viewAt(buoy).toNdc(buoy).norm(), 1e-4f);
  }
}

TEST(Camera, ExplicitTargetAndDistanceAreHonoured) {
  CameraDef def;
  def.auto_target = false;
  def.target_x_m = 20.0;
  def.target_z_m = 10.0;  // 10 m deep
  def.distance_m = 150.0;
  const CameraRig rig(def, paperBounds(), 1280, 720, 4.0);
  const CameraView view = rig.viewAt(Eigen::Vector3f::Zero());
  const Eigen::Vector3f target(20.0f, -10.0f, 0.0f);
  EXPECT_NEAR((view.eye_m - target).norm(), 150.0f, 1e-3f);
  EXPECT_LT(view.toNdc(target).norm(), 1e-4f);
}

TEST(Camera, HorizonIsAboveTheCentreWhenLookingDown) {
  CameraDef def;
  def.elevation_deg = 20.0;
  const CameraRig rig(def, paperBounds(), 1280, 720, 4.0);
  const CameraView view = rig.viewAt(Eigen::Vector3f::Zero());
  EXPECT_NEAR(view.horizonNdcY(), std::tan(20.0f * 3.14159265f / 180.0f) / view.tanHalfFovY, 1e-3f);
}

}  // namespace
}  // namespace buoysim
