// Camera presets: automatic framing keeps the whole system in the picture whichever way
// it lies, the side view is the paper's X-Z plane (X to the right, depth downwards) and the
// plan view has north (+X) up and east (+Y) to the right.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/camera.hpp"
#include "render/frame_renderer.hpp"
#include "render_fixtures.hpp"

namespace buoysim {
namespace {

// The paper's system in the world frame (x = X, y up, z = Y): a line from the anchor at
// (0, -60) up to the buoy at X = 55, the buoy 6.5 m tall with its mast, the whole turned
// by `heading_deg` about the vertical (from +X towards +Y).
std::vector<Eigen::Vector3f> paperPoints(double heading_deg = 0.0) {
  const auto heading = static_cast<float>(heading_deg * std::numbers::pi / 180.0);
  const Eigen::Vector3f along(std::cos(heading), 0.0f, std::sin(heading));
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i <= 20; ++i) {
    const float s = static_cast<float>(i) / 20.0f;  // 0 at the anchor
    points.push_back(55.0f * s * along + Eigen::Vector3f(0.0f, -60.0f * std::pow(1.0f - s, 0.8f), 0.0f));
  }
  points.push_back(55.0f * along + Eigen::Vector3f(0.0f, 6.5f, 0.0f));
  return points;
}

SystemBounds paperBounds(double heading_deg = 0.0) { return boundsOf(paperPoints(heading_deg)); }

// The free region automatic framing fills (camera.cpp), in NDC.
constexpr float kFreeLeft = -0.92f, kFreeRight = 0.74f, kFreeBottom = -0.92f, kFreeTop = 0.62f;

TEST(Camera, AutomaticPerspectiveFramingShowsTheWholeSystemWhicheverWayItLies) {
  for (const double heading : {0.0, 90.0, 200.0}) {
    for (const double azimuth : {45.0, -60.0, 0.0, 135.0}) {
      CameraSettings def;
      def.azimuth_deg = azimuth;
      const SystemBounds bounds = paperBounds(heading);
      const CameraRig rig(def, bounds, 1280, 720, 4.0);
      const CameraView view = rig.viewAt(Eigen::Vector3f::Zero());
      Eigen::Vector2f low(1e9f, 1e9f), high(-1e9f, -1e9f);
      for (const Eigen::Vector3f& point : bounds.points_m) {
        ASSERT_GT((point - view.eye_m).dot(view.forward), 0.0f) << "heading " << heading << ", azimuth " << azimuth;
        const Eigen::Vector2f ndc = view.toNdc(point);
        low = low.cwiseMin(ndc);
        high = high.cwiseMax(ndc);
      }
      const std::string where = "heading " + std::to_string(heading) + ", azimuth " + std::to_string(azimuth);
      EXPECT_GT(low.x(), kFreeLeft - 1e-3f) << where;
      EXPECT_LT(high.x(), kFreeRight + 1e-3f) << where;
      EXPECT_GT(low.y(), kFreeBottom - 1e-3f) << where;
      EXPECT_LT(high.y(), kFreeTop + 1e-3f) << where;
      // Tight: the system spans the free region's width or its height.
      const float fill = std::max((high.x() - low.x()) / (kFreeRight - kFreeLeft),
                                  (high.y() - low.y()) / (kFreeTop - kFreeBottom));
      EXPECT_GT(fill, 0.99f) << where;
      EXPECT_GT(view.eye_m.y(), 0.0f) << "the default camera looks from above the sea, " << where;
    }
  }
}

// The default view looks from the buoy's side: the buoy is much nearer than the anchor, so
// it is drawn large enough to see it heave.
TEST(Camera, DefaultPerspectiveShowsTheBuoyLarge) {
  const SystemBounds bounds = paperBounds();
  const CameraRig rig(CameraSettings{}, bounds, 1280, 720, 4.0);
  const CameraView view = rig.viewAt(Eigen::Vector3f::Zero());
  const Eigen::Vector3f buoyTop(55.0f, 4.0f, 0.0f), buoyBottom(55.0f, 0.0f, 0.0f);
  const float hull_px = (view.toPixel(buoyTop, 1280, 720) - view.toPixel(buoyBottom, 1280, 720)).norm();
  EXPECT_GT(hull_px, 70.0f);
  EXPECT_LT((buoyBottom - view.eye_m).norm(), 0.8f * (Eigen::Vector3f(0.0f, -60.0f, 0.0f) - view.eye_m).norm());
}

TEST(Camera, PlanViewHasNorthUpAndEastRight) {
  CameraSettings def;
  def.preset = ViewPreset::Top;
  const SystemBounds bounds = paperBounds(30.0);
  const CameraRig rig(def, bounds, 1280, 720, 4.0);
  const CameraView view = rig.viewAt(Eigen::Vector3f::Zero());
  EXPECT_TRUE(view.orthographic);
  EXPECT_FALSE(view.section);
  EXPECT_GT(view.horizonNdcY(), 1.0f) << "no sky in a plan view";
  const Eigen::Vector2f origin = view.toPixel({10.0f, -20.0f, 5.0f}, 1280, 720);
  const Eigen::Vector2f north = view.toPixel({11.0f, -20.0f, 5.0f}, 1280, 720);  // +X
  const Eigen::Vector2f east = view.toPixel({10.0f, -20.0f, 6.0f}, 1280, 720);   // +Y is world +z
  const Eigen::Vector2f deeper = view.toPixel({10.0f, -40.0f, 5.0f}, 1280, 720);
  EXPECT_LT(north.y(), origin.y() - 1.0f);
  EXPECT_NEAR(north.x(), origin.x(), 1e-3f);
  EXPECT_GT(east.x(), origin.x() + 1.0f);
  EXPECT_NEAR(east.y(), origin.y(), 1e-3f);
  EXPECT_NEAR((deeper - origin).norm(), 0.0f, 1e-3f) << "straight down";
  // A metre is as many pixels north as east, and the system is inside the free region.
  EXPECT_NEAR(origin.y() - north.y(), east.x() - origin.x(), 1e-3f);
  for (const Eigen::Vector3f& point : bounds.points_m) {
    const Eigen::Vector2f ndc = view.toNdc(point);
    EXPECT_GT(ndc.x(), kFreeLeft - 1e-3f);
    EXPECT_LT(ndc.x(), kFreeRight + 1e-3f);
    EXPECT_GT(ndc.y(), kFreeBottom - 1e-3f);
    EXPECT_LT(ndc.y(), kFreeTop + 1e-3f);
  }
}

TEST(Camera, SideViewIsTheXZPlaneWithXRightAndDepthDown) {
  CameraSettings def;
  def.preset = ViewPreset::Side;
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
  EXPECT_TRUE(view.section);
  for (const auto& point : paperBounds().points_m) EXPECT_LT(view.toNdc(point).cwiseAbs().maxCoeff(), 0.95f);
}

TEST(Camera, FollowPresetKeepsTheBuoyInTheMiddle) {
  CameraSettings def;
  def.preset = ViewPreset::Follow;
  const CameraRig rig(def, paperBounds(), 1280, 720, 4.0);
  for (const float x : {10.0f, 55.0f}) {
    const Eigen::Vector3f buoy(x, 1.5f, 0.0f);
    EXPECT_LT(rig.viewAt(buoy).toNdc(buoy).norm(), 1e-4f);
  }
}

TEST(Camera, ExplicitTargetAndDistanceAreHonoured) {
  CameraSettings def;
  def.autoTarget = false;
  def.targetX_m = 20.0;
  def.targetZ_down_m = 10.0;  // 10 m deep
  def.distance_m = 150.0;
  const CameraRig rig(def, paperBounds(), 1280, 720, 4.0);
  const CameraView view = rig.viewAt(Eigen::Vector3f::Zero());
  const Eigen::Vector3f target(20.0f, -10.0f, 0.0f);
  EXPECT_NEAR((view.eye_m - target).norm(), 150.0f, 1e-3f);
  EXPECT_LT(view.toNdc(target).norm(), 1e-4f);
}

TEST(Camera, HorizonIsAboveTheCentreWhenLookingDown) {
  CameraSettings def;
  def.elevation_deg = 20.0;
  const CameraRig rig(def, paperBounds(), 1280, 720, 4.0);
  const CameraView view = rig.viewAt(Eigen::Vector3f::Zero());
  EXPECT_NEAR(view.horizonNdcY(), std::tan(20.0f * 3.14159265f / 180.0f) / view.tanHalfFovY, 1e-3f);
}

}  // namespace
}  // namespace buoysim
