// Pixels of a known scene: sky above and water below the horizon, the buoy and the rope
// where their projections say, the colour bar, determinism, and the colour map's direction.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "pixel_checks.hpp"
#include "render/colormap.hpp"
#include "render/frame_renderer.hpp"
#include "render/system_mesh.hpp"
#include "render_fixtures.hpp"

namespace buoysim {
namespace {

using test::distance;
using test::pixelAt;
using test::Rgb;

class FrameRendererTest : public ::testing::Test {
 protected:
  Model model{test::paperModelDef()};
  Frame frame = test::syntheticFrame(model, 130.0);
};

TEST_F(FrameRendererTest, SkyAboveAndWaterBelowTheHorizon) {
  FrameRenderer renderer(model, test::testPicture(640, 360, 4, ViewPreset::Perspective), "test", frame);
  const RgbaImage& image = renderer.render(frame);
  const CameraView view = renderer.viewOf(frame);
  const double horizon_px = 0.5 * (1.0 - view.horizonNdcY()) * image.height;
  ASSERT_GT(horizon_px, 20.0);
  ASSERT_LT(horizon_px, image.height - 20.0);
  // A column clear of the overlay's panels and of the rope.
  for (const double x : {0.30 * image.width, 0.75 * image.width}) {
    const Rgb sky = pixelAt(image, x, horizon_px - 8.0);
    const Rgb water = pixelAt(image, x, horizon_px + 0.25 * (image.height - horizon_px));
    EXPECT_GT(sky.b, 170.0) << "x " << x << " in " << test::savedForInspection(image, "sky_water");
    EXPECT_GE(sky.b, sky.r) << "x " << x;
    EXPECT_LT(water.luminance(), sky.luminance() - 40.0) << "x " << x;
    EXPECT_GT(water.b, water.r) << "x " << x;  // the sea is blue-green
    EXPECT_GT(water.g, water.r) << "x " << x;
  }
}

TEST_F(FrameRendererTest, BuoyIsWhereItsProjectionSays) {
  FrameRenderer renderer(model, test::testPicture(640, 360, 4, ViewPreset::Follow), "test", frame);
  const RgbaImage& image = renderer.render(frame);
  const CameraView view = renderer.viewOf(frame);
  // Half-way up the part of the hull above the water, facing the camera.
  const double emerged_m = model.buoy.height_m - frame.buoyDraft_m;
  const Eigen::Vector3f onHull =
      nodePosition(frame, 0) + Eigen::Vector3f(0.0f, static_cast<float>(frame.buoyDraft_m + 0.5 * emerged_m), 0.0f);
  const Eigen::Vector2f at = view.toPixel(onHull, image.width, image.height);
  const Rgb hull = pixelAt(image, at.x(), at.y());
  EXPECT_GT(hull.r, 150.0);  // yellow
  EXPECT_GT(hull.g, 90.0);
  EXPECT_LT(hull.b, 0.6 * hull.r);
  // Beside it, sky or sea, not yellow.
  const float hullWidth_px = (view.toPixel(onHull + Eigen::Vector3f(0.5f, 0.0f, 0.0f), image.width, image.height) -
                              view.toPixel(onHull, image.width, image.height))
                                 .norm();
  const Rgb beside = pixelAt(image, at.x() + 4.0 * hullWidth_px, at.y());
  EXPECT_GT(beside.b, beside.r);
}

// Rope pixels along the projected rope path, in the side view: each sampled element
// midpoint is much closer to its colour-map colour than the water next to it is.
TEST_F(FrameRendererTest, RopeIsDrawnAlongItsProjectedPath) {
  const Frame bright = test::syntheticFrame(model, 130.0, 900.0, 900.0);
  FrameRenderer renderer(model, test::testPicture(1280, 720, 4, ViewPreset::Side), "test", bright);
  const RgbaImage& image = renderer.render(bright);
  const CameraView view = renderer.viewOf(bright);
  const Rgb expected = test::toRgb(renderer.tensionScale().colour(900.0));
  int matches = 0, samples = 0;
  for (int e = 2; e < bright.nodeCount() - 3; ++e) {
    if (e >= 9 && e <= 12) continue;  // the clump sits on node 11
    const Eigen::Vector3f middle = 0.5f * (nodePosition(bright, e) + nodePosition(bright, e + 1));
    const Eigen::Vector2f at = view.toPixel(middle, image.width, image.height);
    const Rgb rope = pixelAt(image, at.x(), at.y());
    const Rgb water = pixelAt(image, at.x() + 14.0, at.y());
    ++samples;
    if (distance(rope, expected) < 0.6 * distance(water, expected) && distance(rope, water) > 80.0) ++matches;
  }
  EXPECT_GE(matches, samples * 9 / 10) << matches << " of " << samples << " in "
                                       << test::savedForInspection(image, "rope_path");
}

TEST_F(FrameRendererTest, ColourBarShowsTheMapFromLowToHigh) {
  FrameRenderer renderer(model, test::testPicture(640, 360, 4, ViewPreset::Perspective), "test", frame);
  const RgbaImage& image = renderer.render(frame);
  const PixelRect& bar = renderer.colourBar();
  const double x = 0.5 * (bar.x0 + bar.x1);
  for (const double s : {0.05, 0.5, 0.95}) {
    const double y = bar.y1 - s * (bar.y1 - bar.y0);
    EXPECT_LT(distance(pixelAt(image, x, y), test::toRgb(viridis(s))), 30.0) << "at s = " << s;
  }
}

TEST_F(FrameRendererTest, SameFrameGivesIdenticalPixels) {
  FrameRenderer first(model, test::testPicture(640, 360, 4, ViewPreset::Perspective), "test", frame);
  const RgbaImage a = first.render(frame);
  FrameRenderer second(model, test::testPicture(640, 360, 4, ViewPreset::Perspective), "test", frame);
  const RgbaImage b = second.render(frame);
  EXPECT_TRUE(a.pixels == b.pixels);
  EXPECT_TRUE(first.render(frame).pixels == a.pixels);
}

// Viridis brightens from dark purple to yellow: a higher tension must give a brighter,
// greener rope at the same place.
TEST_F(FrameRendererTest, HigherTensionMovesTheRopeUpTheColourMap) {
  const Frame low = test::syntheticFrame(model, 130.0, 150.0, 150.0);
  const Frame high = test::syntheticFrame(model, 130.0, 850.0, 850.0);
  FrameRenderer renderer(model, test::testPicture(1280, 720, 4, ViewPreset::Side), "test", low);
  const RgbaImage lowImage = renderer.render(low);
  const RgbaImage highImage = renderer.render(high);
  const CameraView view = renderer.viewOf(low);
  for (const int e : {4, 20, 30}) {
    const Eigen::Vector3f middle = 0.5f * (nodePosition(low, e) + nodePosition(low, e + 1));
    const Eigen::Vector2f at = view.toPixel(middle, lowImage.width, lowImage.height);
    const Rgb lowRope = pixelAt(lowImage, at.x(), at.y()), highRope = pixelAt(highImage, at.x(), at.y());
    EXPECT_GT(highRope.luminance(), lowRope.luminance() + 40.0)
        << "element " << e << " in " << test::savedForInspection(lowImage, "tension_low") << " and "
        << test::savedForInspection(highImage, "tension_high");
    EXPECT_GT(highRope.g, lowRope.g + 40.0) << "element " << e;
  }
}

// Mean and standard deviation of the luminance over a square of pixels.
std::pair<double, double> luminanceStatistics(const RgbaImage& image, const Eigen::Vector2f& centre, int half_px) {
  double sum = 0.0, sumSquares = 0.0;
  int count = 0;
  for (int dy = -half_px; dy <= half_px; ++dy) {
    for (int dx = -half_px; dx <= half_px; ++dx) {
      const double l = pixelAt(image, centre.x() + static_cast<float>(dx), centre.y() + static_cast<float>(dy)).luminance();
      sum += l;
      sumSquares += l * l;
      ++count;
    }
  }
  const double mean = sum / count;
  return {mean, std::sqrt(std::max(sumSquares / count - mean * mean, 0.0))};
}

// Seen straight down, the sand 60 m below shows through the water: brighter and greener
// than the same pixels when the seabed lies 600 m down, and with the texture of its
// ripples and patches, which the deep sea's own glow has not.
TEST_F(FrameRendererTest, SeabedShowsThroughTheWater) {
  ModelDef deepDef = test::paperModelDef();
  deepDef.water.depth_m = 600.0;
  deepDef.line.segments.front().length_m = 800.0;
  const Model deepModel(deepDef);
  const Frame deepFrame = test::syntheticFrame(deepModel, 130.0);
  FrameRenderer shallow(model, test::testPicture(640, 360, 4, ViewPreset::Top), "test", frame);
  FrameRenderer deep(deepModel, test::testPicture(640, 360, 4, ViewPreset::Top), "test", deepFrame);
  const RgbaImage shallowImage = shallow.render(frame);
  const RgbaImage deepImage = deep.render(deepFrame);
  const CameraView view = shallow.viewOf(frame);
  // Open seabed east of the rope, clear of the anchor's shadow, in both frames.
  const Eigen::Vector2f at = view.toPixel({20.0f, -60.0f, 12.0f}, shallowImage.width, shallowImage.height);
  ASSERT_LT((deep.viewOf(deepFrame).toPixel({20.0f, -600.0f, 12.0f}, deepImage.width, deepImage.height) - at).norm(),
            0.5f);
  const Rgb sand = pixelAt(shallowImage, at.x(), at.y()), sea = pixelAt(deepImage, at.x(), at.y());
  const std::string pictures =
      test::savedForInspection(shallowImage, "seabed_60m") + " and " + test::savedForInspection(deepImage, "seabed_600m");
  EXPECT_GT(sand.luminance(), sea.luminance() + 20.0) << pictures;
  EXPECT_GT(sand.g, sea.g + 25.0) << pictures;
  const auto [sandMean, sandTexture] = luminanceStatistics(shallowImage, at, 12);
  const auto [seaMean, seaTexture] = luminanceStatistics(deepImage, at, 12);
  EXPECT_GT(sandTexture, 2.0 * seaTexture + 1.0) << "mean " << sandMean << " vs " << seaMean << " in " << pictures;
}

// The plan view: north (+X) up, so the anchor (X = 0) straight below the buoy (X = 55);
// the buoy's hull and foam show at its place, and the anchor block stands out on the sand
// in its contact shadow.
TEST_F(FrameRendererTest, TopViewShowsTheBuoyAndTheAnchorWhereTheyMust) {
  FrameRenderer renderer(model, test::testPicture(1280, 720, 4, ViewPreset::Top), "test", frame);
  const RgbaImage& image = renderer.render(frame);
  const CameraView view = renderer.viewOf(frame);
  const int w = image.width, h = image.height;
  const Eigen::Vector3f buoy = nodePosition(frame, 0), anchor = nodePosition(frame, frame.nodeCount() - 1);
  const Eigen::Vector2f buoyAt = view.toPixel(buoy, w, h), anchorAt = view.toPixel(anchor, w, h);
  EXPECT_GT(anchorAt.y(), buoyAt.y() + 0.5f * static_cast<float>(h)) << "north up";
  EXPECT_NEAR(anchorAt.x(), buoyAt.x(), 1.0f);
  const std::string picture = test::savedForInspection(image, "top_view");
  // The hull (yellow) or its foam collar (white) within 0.7 m of the buoy's axis: red
  // there, as water has none.
  const float metre_px = (view.toPixel(buoy + Eigen::Vector3f::UnitZ(), w, h) - buoyAt).norm();
  double reddest = 0.0;
  for (float dx = -0.7f; dx <= 0.7f; dx += 0.1f) {
    for (float dz = -0.7f; dz <= 0.7f; dz += 0.1f)
      reddest = std::max(reddest, pixelAt(image, buoyAt.x() + dz * metre_px, buoyAt.y() - dx * metre_px).r);
  }
  EXPECT_GT(reddest, 150.0) << picture;
  EXPECT_LT(pixelAt(image, buoyAt.x() + 6.0f * metre_px, buoyAt.y()).r, 90.0) << picture;
  // The block against the sand 8 m east of it; just beside the block, the shadow.
  const Rgb block = pixelAt(image, anchorAt.x(), anchorAt.y());
  const Rgb sand = pixelAt(image, anchorAt.x() + 8.0f * metre_px, anchorAt.y());
  const Rgb shadow = pixelAt(image, anchorAt.x() + 1.8f * metre_px, anchorAt.y());
  EXPECT_GT(distance(block, sand), 40.0) << picture;
  EXPECT_LT(shadow.luminance(), sand.luminance() - 6.0) << picture;
}

// The buoy's extremes over a video widen the framing: a buoy swung round far from where it
// sits in the reference frame is still inside the picture: in the plan view 60 m west of
// the anchor, in the perspective view right under the camera that frames the reference.
TEST_F(FrameRendererTest, FramingHoldsTheBuoysExtremes) {
  for (const ViewPreset preset : {ViewPreset::Perspective, ViewPreset::Top}) {
    FrameRenderer plain(model, test::testPicture(640, 360, 4, preset), "test", frame);
    const CameraView plainView = plain.viewOf(frame);
    const Vec3 swung = preset == ViewPreset::Top ? Vec3(20.0, -60.0, 0.45)
                                                 : Vec3(plainView.eye_m.x(), plainView.eye_m.z(), 0.45);
    RendererOptions options;
    options.buoyExtremes_m = {swung};
    FrameRenderer widened(model, test::testPicture(640, 360, 4, preset), "test", frame, options);
    const auto inPicture = [&](const CameraView& view) {
      const Eigen::Vector4f clip = view.clipFromWorld * worldPoint(swung).homogeneous();
      const Eigen::Vector2f ndc = view.toNdc(worldPoint(swung));
      return clip.w() > 0.0f && std::max(std::abs(ndc.x()), std::abs(ndc.y())) < 0.95f;
    };
    EXPECT_FALSE(inPicture(plainView)) << "outside without the extremes";
    EXPECT_TRUE(inPicture(widened.viewOf(frame)));
  }
}

// The plan view draws the watch circle: its dashes lie on the circle about the anchor
// through the buoy's furthest position, in the marks' pale yellow, and only when given.
TEST_F(FrameRendererTest, TopViewDrawsTheWatchCircleOnTheWater) {
  WatchCircle circle;
  circle.maxDistance_m = 56.0;
  circle.meanX_m = 55.0;
  circle.meanY_m = 0.0;
  circle.meanOffset_m = 55.0;
  circle.radius95_m = 5.0;
  RendererOptions options;
  options.watchCircle = circle;
  FrameRenderer without(model, test::testPicture(1280, 720, 4, ViewPreset::Top), "test", frame);
  FrameRenderer with(model, test::testPicture(1280, 720, 4, ViewPreset::Top), "test", frame, options);
  const RgbaImage plain = without.render(frame);
  const RgbaImage& marked = with.render(frame);
  const std::string picture = test::savedForInspection(marked, "watch_circle_top");
  const CameraView view = with.viewOf(frame);
  const Eigen::Vector3f anchor = nodePosition(frame, frame.nodeCount() - 1);
  const auto pale = [](const test::Rgb& c) { return c.r > 200.0 && c.g > 180.0 && c.b > 100.0 && c.b < c.r - 40.0; };
  // Of points every 2 degrees along each circle, within the picture, a third or more lands
  // on a dash (a dash takes half of its sector), and none of the plain picture's.
  const auto countOnCircle = [&](const RgbaImage& image, const Eigen::Vector3f& centre, float radius_m) {
    int on = 0, inside = 0;
    for (int k = 0; k < 180; ++k) {
      const float a = static_cast<float>(k) * 2.0f * std::numbers::pi_v<float> / 180.0f;
      const Eigen::Vector3f p = centre + radius_m * Eigen::Vector3f(std::cos(a), 0.0f, std::sin(a));
      const Eigen::Vector2f px = view.toPixel(p, image.width, image.height);
      if (px.x() < 0.0f || px.y() < 0.0f || px.x() >= static_cast<float>(image.width) ||
          px.y() >= static_cast<float>(image.height))
        continue;
      ++inside;
      if (pale(test::pixelAt(image, px.x(), px.y()))) ++on;
    }
    return std::pair{on, inside};
  };
  const Eigen::Vector3f mean(55.0f, anchor.y(), 0.0f);
  for (const auto& [centre, radius_m] : {std::pair{anchor, 56.0f}, std::pair{mean, 5.0f}}) {
    const auto [on, inside] = countOnCircle(marked, centre, radius_m);
    ASSERT_GT(inside, 20) << picture;
    EXPECT_GT(on, inside / 3) << "radius " << radius_m << ": " << picture;
    EXPECT_EQ(countOnCircle(plain, centre, radius_m).first, 0) << "radius " << radius_m;
  }
}

TEST_F(FrameRendererTest, OddSizesAreMadeEven) {
  FrameRenderer renderer(model, test::testPicture(321, 241, 0, ViewPreset::Side), "test", frame);
  EXPECT_EQ(renderer.width(), 320);
  EXPECT_EQ(renderer.height(), 240);
  EXPECT_EQ(renderer.render(frame).pixels.size(), 320u * 240u * 4u);
}

}  // namespace
}  // namespace buoysim
