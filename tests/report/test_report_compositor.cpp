// The report layout: the frame is split as asked, its left part is exactly the plain 3-D
// view at the split width, the panels fill the right strip and follow the frame, and the
// preview pass fixes axes that hold every sample.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "analysis/run_analysis.hpp"
#include "core/model/model.hpp"
#include "core/simulation.hpp"
#include "core/statics/statics.hpp"
#include "plot/report_panels.hpp"
#include "plot/units.hpp"
#include "render/frame_renderer.hpp"
#include "render_fixtures.hpp"
#include "report/report_compositor.hpp"
#include "report/report_preview.hpp"

namespace buoysim {
namespace {

using test::paperModelDef;
using test::syntheticFrame;
using test::testPicture;

// The whole frame of a report video, and the panels' share of its width.
RenderSettings reportFrame() { return testPicture(800, 400); }
constexpr double kPanelFraction = 0.4;

ReportPreview previewOf(const Model& model, int frames) {
  ReportPreview preview;
  for (int k = 0; k < frames; ++k) preview.add(syntheticFrame(model, 120.0 + k, 500.0 + 40.0 * k));
  return preview;
}

// Pixels of image in columns [x0, x1) and rows [y0, y1) that differ between a and b.
int differingPixels(const RgbaImage& a, const RgbaImage& b, int x0, int x1, int y0, int y1) {
  int count = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      if (!std::equal(a.pixel(x, y), a.pixel(x, y) + 4, b.pixel(x, y))) ++count;
  return count;
}

// The bounding box (x0, x1, y0, y1) of the pixels in columns [x0, x1) and rows [y0, y1)
// that differ between a and b; empty (x0 > x1) if none.
std::array<int, 4> differingBox(const RgbaImage& a, const RgbaImage& b, int x0, int x1, int y0, int y1) {
  std::array<int, 4> box{x1, x0, y1, y0};
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      if (!std::equal(a.pixel(x, y), a.pixel(x, y) + 4, b.pixel(x, y))) {
        box = {std::min(box[0], x), std::max(box[1], x), std::min(box[2], y), std::max(box[3], y)};
      }
  return box;
}

TEST(ReportSplit, SharesTheWidthInEvenParts) {
  RenderSettings picture = reportFrame();
  ReportSplit split = reportSplit(picture, kPanelFraction);
  EXPECT_EQ(split.panels_px, 320);
  EXPECT_EQ(split.view_px, 480);
  EXPECT_EQ(split.height_px, 400);
  picture.width_px = 1281;  // made even first, as the renderer does
  picture.height_px = 721;
  split = reportSplit(picture, 0.33);
  EXPECT_EQ(split.view_px + split.panels_px, 1280);
  EXPECT_EQ(split.panels_px % 2, 0);
  EXPECT_NEAR(split.panels_px, 0.33 * 1280, 2.0);
  EXPECT_EQ(split.height_px, 720);
}

TEST(ReportCompositor, LeftPartIsThePlainViewAtTheSplitWidth) {
  const Model model(paperModelDef());
  const Frame reference = syntheticFrame(model, 0.0);
  const RenderSettings picture = reportFrame();
  ReportCompositor compositor(model, picture, kPanelFraction, "report", reference, previewOf(model, 10));
  ASSERT_EQ(compositor.width(), 800);
  ASSERT_EQ(compositor.height(), 400);
  RenderSettings plain = picture;
  plain.width_px = compositor.split().view_px;
  FrameRenderer renderer(model, plain, "report", reference);
  const Frame frame = syntheticFrame(model, 124.0, 660.0);
  const RgbaImage& composite = compositor.render(frame);
  const RgbaImage& alone = renderer.render(frame);
  ASSERT_EQ(alone.width, compositor.split().view_px);
  for (int y = 0; y < alone.height; ++y)
    ASSERT_TRUE(std::equal(alone.pixel(0, y), alone.pixel(0, y) + alone.rowBytes(), composite.pixel(0, y)))
        << "row " << y;
}

TEST(ReportCompositor, PanelsFillTheStripAndFollowTheFrame) {
  const Model model(paperModelDef());
  const Frame reference = syntheticFrame(model, 0.0);
  const RenderSettings picture = reportFrame();
  ReportCompositor compositor(model, picture, kPanelFraction, "report", reference, previewOf(model, 10));
  const int x0 = compositor.split().view_px, x1 = compositor.width(), h = compositor.height();
  const RgbaImage early = compositor.render(syntheticFrame(model, 121.0, 540.0));

  // The strip is a white page with dark ink (frames, text) on it, and opaque.
  int white = 0, ink = 0;
  for (int y = 0; y < h; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* p = early.pixel(x, y);
      EXPECT_EQ(p[3], 255) << x << "," << y;
      if (p[0] == 255 && p[1] == 255 && p[2] == 255) ++white;
      if (p[0] < 80 && p[1] < 80 && p[2] < 80) ++ink;
    }
  const int stripPixels = (x1 - x0) * h;
  EXPECT_GT(white, stripPixels / 2);
  EXPECT_GT(ink, stripPixels / 200);

  // A later frame moves the trace's cursor (the lower 40 %) and the profile (the upper
  // 60 %); the same frame drawn by a fresh compositor gives the same pixels.
  const RgbaImage late = compositor.render(syntheticFrame(model, 128.0, 820.0));
  EXPECT_GT(differingPixels(early, late, x0, x1, static_cast<int>(0.6 * h), h), 200);
  EXPECT_GT(differingPixels(early, late, x0, x1, 0, static_cast<int>(0.6 * h)), 50);
  ReportCompositor fresh(model, picture, kPanelFraction, "report", reference, previewOf(model, 10));
  EXPECT_EQ(differingPixels(early, fresh.render(syntheticFrame(model, 121.0, 540.0)), 0, x1, 0, h), 0);
}

// A video of one frame (a still for a report) has no time span for the trace's axis.
TEST(ReportCompositor, OneFrameVideoDraws) {
  const Model model(paperModelDef());
  const Frame reference = syntheticFrame(model, 0.0);
  ReportCompositor compositor(model, reportFrame(), kPanelFraction, "report", reference, previewOf(model, 1));
  const RgbaImage& image = compositor.render(syntheticFrame(model, 120.0, 500.0));
  EXPECT_EQ(image.width, 800);
  EXPECT_EQ(image.pixel(image.width - 1, 0)[3], 255);
}

TEST(ReportPreview, AxesHoldEverySampleOfTheWindow) {
  const Model model(paperModelDef());
  const ReportPreview preview = previewOf(model, 10);
  ASSERT_EQ(preview.time_s().size(), 10u);
  EXPECT_DOUBLE_EQ(preview.time_s().front(), 120.0);
  const auto [low, high] = std::minmax_element(preview.topTension_N().begin(), preview.topTension_N().end());
  const double low_kN = kilonewtonsFromNewtons(*low), high_kN = kilonewtonsFromNewtons(*high);
  const AxisRange tension = preview.tension_kN();
  EXPECT_NEAR(tension.low(), low_kN - 0.1 * (high_kN - low_kN), 1e-12);  // 10 % either side
  EXPECT_NEAR(tension.high(), high_kN + 0.1 * (high_kN - low_kN), 1e-12);
  const AxisRange x = preview.along_m();  // in the plane +X: X itself
  EXPECT_DOUBLE_EQ(x.low(), 0.0);    // the anchor
  EXPECT_DOUBLE_EQ(x.high(), 55.0);  // the synthetic buoy
}

// The synthetic frame turned by heading_deg about the anchor's vertical.
Frame turned(Frame frame, double heading_deg) {
  const double c = std::cos(heading_deg * std::numbers::pi / 180.0);
  const double s = std::sin(heading_deg * std::numbers::pi / 180.0);
  for (std::size_t i = 0; i < frame.nodeX_m.size(); ++i) {
    const double x = frame.nodeX_m[i], y = frame.nodeY_m[i];
    frame.nodeX_m[i] = c * x - s * y;
    frame.nodeY_m[i] = s * x + c * y;
  }
  return frame;
}

// A line along 60°: the preview's plane goes through the anchor and the buoy, its axis
// holds the distances along it (0 to 55 m, as the same line along +X), and the profile
// panel draws the line as it draws the line along +X: the same pixels above the axis label.
TEST(ReportPreview, ProfilePanelIsInThePlaneThroughTheAnchorAndTheMeanBuoy) {
  const Model model(paperModelDef());
  ReportPreview alongX(mooringSiteOf(model)), along60(mooringSiteOf(model));
  for (int k = 0; k < 10; ++k) {
    alongX.add(syntheticFrame(model, 120.0 + k, 500.0 + 40.0 * k));
    along60.add(turned(syntheticFrame(model, 120.0 + k, 500.0 + 40.0 * k), 60.0));
  }
  EXPECT_TRUE(alongX.plane().isPlusX());
  EXPECT_NEAR(along60.plane().heading_deg(), 60.0, 1e-9);
  EXPECT_NEAR(along60.along_m().low(), 0.0, 1e-9);
  EXPECT_NEAR(along60.along_m().high(), 55.0, 1e-9);

  const Frame reference = syntheticFrame(model, 0.0);
  ReportCompositor straight(model, reportFrame(), kPanelFraction, "report", reference, alongX);
  ReportCompositor turnedLine(model, reportFrame(), kPanelFraction, "report", reference, along60);
  EXPECT_NEAR(turnedLine.profilePlane().heading_deg(), 60.0, 1e-9);
  const RgbaImage a = straight.render(syntheticFrame(model, 124.0, 660.0));
  const RgbaImage b = turnedLine.render(turned(syntheticFrame(model, 124.0, 660.0), 60.0));
  const int x0 = straight.split().view_px, h = straight.height();
  // The profile panel is the upper 60 %; its axis label ("X" or "along 60°") is at its foot.
  // Above it, only the plan inset differs (the line seen from above points another way): a
  // small square, where the line itself spans the whole panel.
  const std::array<int, 4> inset = differingBox(a, b, x0, a.width, 0, static_cast<int>(0.5 * h));
  ASSERT_LE(inset[0], inset[1]) << "the plan insets differ";
  EXPECT_LT(inset[1] - inset[0], static_cast<int>(0.45 * (a.width - x0)));
  EXPECT_LT(inset[3] - inset[2], static_cast<int>(0.3 * h));
  EXPECT_GT(differingPixels(a, b, x0, a.width, static_cast<int>(0.5 * h), static_cast<int>(0.6 * h)), 0);
}

TEST(ReportPreview, FirstPassFollowsTheSimulationAndStopsWhenAsked) {
  ModelDef def = paperModelDef();
  def.line.elements = 12;
  const Model model(def);
  const StaticsResult statics = solveStatics(model);
  ASSERT_TRUE(statics.converged);
  SimulationDef simulation;
  const std::vector<double> times_s = {10.0, 10.5, 11.0, 11.5};
  const ReportPreview preview = previewReport(model, simulation, statics.state, times_s, {});
  ASSERT_EQ(preview.time_s(), times_s);
  // The trace is the simulation's own top tension at those times.
  std::vector<double> direct_N;
  SimulationDef shorter = simulation;
  shorter.duration_s = times_s.back();
  simulate(model, shorter, statics.state, times_s, [&](const Frame& frame) {
    direct_N.push_back(frame.topTension_N());
    return true;
  });
  EXPECT_EQ(preview.topTension_N(), direct_N);
  int asked = 0;
  const ReportPreview stopped = previewReport(model, simulation, statics.state, times_s, [&] { return ++asked < 2; });
  EXPECT_EQ(stopped.time_s().size(), 2u);
}

}  // namespace
}  // namespace buoysim

namespace buoysim {
namespace {

// A buoy going round a circle of 2 m about (55, 0) in ten frames, 36 degrees apart.
ReportPreview circlingPreview(const Model& model) {
  ReportPreview preview(mooringSiteOf(model));
  for (int k = 0; k < 10; ++k) {
    Frame frame = syntheticFrame(model, 120.0 + k);
    const double angle = 2.0 * std::numbers::pi * k / 10.0;
    frame.nodeX_m.front() = 55.0 + 2.0 * std::cos(angle);
    frame.nodeY_m.front() = 2.0 * std::sin(angle);
    preview.add(frame);
  }
  return preview;
}

TEST(ReportPreview, BuoyExtremesAndWatchCircleComeFromTheTrack) {
  const Model model(paperModelDef());
  const ReportPreview preview = circlingPreview(model);
  const std::vector<Vec3> extremes = preview.buoyExtremes_m();
  ASSERT_EQ(extremes.size(), 10u);  // eight directions, highest and lowest
  // Furthest north is the frame at 0 degrees, furthest south the one at 180.
  EXPECT_NEAR(extremes[0].x(), 57.0, 1e-12);
  EXPECT_NEAR(extremes[0].y(), 0.0, 1e-12);
  EXPECT_NEAR(extremes[4].x(), 53.0, 1e-12);
  // East (90 degrees): the frames at 72 and 108 degrees reach 2 sin 72 east alike; the first.
  EXPECT_NEAR(extremes[2].y(), 2.0 * std::sin(0.4 * std::numbers::pi), 1e-12);
  const std::optional<WatchCircle> circle = preview.watchCircle();
  ASSERT_TRUE(circle);
  EXPECT_NEAR(circle->meanX_m, 55.0, 1e-12);
  EXPECT_NEAR(circle->meanY_m, 0.0, 1e-12);
  EXPECT_NEAR(circle->radius95_m, 2.0, 1e-12);
  EXPECT_NEAR(circle->maxDistance_m, 57.0, 1e-12);
  EXPECT_FALSE(ReportPreview(mooringSiteOf(model)).watchCircle());
  EXPECT_TRUE(ReportPreview(mooringSiteOf(model)).buoyExtremes_m().empty());
}

TEST(ReportPreview, PlanExtentsHoldTheLineAndTheAnchor) {
  const Model model(paperModelDef());
  const ReportPreview preview = circlingPreview(model);
  const AxisRange east = preview.planEast_m(), north = preview.planNorth_m();
  // Every node north from 0 (the anchor) to 57, east from -2 to 2; padded by 8 % of 57.
  EXPECT_NEAR(north.low(), -0.08 * 57.0, 1e-9);
  EXPECT_NEAR(north.high(), 57.0 + 0.08 * 57.0, 1e-9);
  EXPECT_NEAR(east.low(), -2.0 * std::sin(0.4 * std::numbers::pi) - 0.08 * 57.0, 1e-9);
}

// The profile panel's plan inset shows the line seen from above: it changes with the
// line's heading and with the buoy's place on its track, and is left out without extents.
TEST(ReportPanels, PlanInsetFollowsTheLineSeenFromAbove) {
  const Model model(paperModelDef());
  const Frame frame = syntheticFrame(model, 121.0);
  ReportPanelsDef def;
  def.width_px = 480;
  def.height_px = 600;
  def.x_m = AxisRange{0.0, 60.0};
  ReportPanelsDef withInset = def;
  withInset.planEast_m = AxisRange{-30.0, 30.0};
  withInset.planNorth_m = AxisRange{-5.0, 60.0};
  const std::vector<double> trackX = {55.0, 50.0, 45.0}, trackY = {0.0, 10.0, 20.0};
  std::vector<double> turnedY(frame.nodeX_m.size());
  for (std::size_t i = 0; i < turnedY.size(); ++i) turnedY[i] = 0.3 * frame.nodeX_m[i];
  const auto draw = [&](const ReportPanelsDef& panelsDef, std::span<const double> nodeY, std::size_t trackNow) {
    PlanInsetFrame plan{frame.nodeX_m, nodeY, trackX, trackY, trackNow, 0.0, 0.0};
    ReportPanelFrame panelFrame;
    panelFrame.time_s = frame.time_s;
    panelFrame.nodeX_m = frame.nodeX_m;
    panelFrame.nodeZ_down_m = frame.nodeZ_m;
    panelFrame.plan = &plan;
    ReportPanels panels(panelsDef);
    RgbaImage image(panelsDef.width_px, panelsDef.height_px);
    panels.draw(panelFrame, image.pixels, static_cast<int>(image.rowBytes()), PixelLayout::Rgba8);
    return image;
  };
  const RgbaImage none = draw(def, frame.nodeY_m, 1), inset = draw(withInset, frame.nodeY_m, 1);
  const RgbaImage turned = draw(withInset, turnedY, 1), later = draw(withInset, frame.nodeY_m, 3);
  EXPECT_GT(differingPixels(none, inset, 0, def.width_px, 0, def.height_px), 500);
  EXPECT_GT(differingPixels(inset, turned, 0, def.width_px, 0, def.height_px), 50);
  EXPECT_GT(differingPixels(inset, later, 0, def.width_px, 0, def.height_px), 20);
  // A plan of mismatched arrays is refused.
  const std::vector<double> shortY = {0.0};
  EXPECT_THROW(draw(withInset, shortY, 1), std::invalid_argument);
}

}  // namespace
}  // namespace buoysim
