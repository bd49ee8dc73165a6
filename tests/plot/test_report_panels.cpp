#include <gtest/gtest.h>

#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "plot/plot_axes.hpp"
#include "plot/report_panels.hpp"
#include "synthetic_data.hpp"

namespace buoysim {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 720;
constexpr int kStride = kWidth * 4 + 32;  // padded rows: the padding must stay untouched
constexpr std::uint8_t kSentinel = 0x5A;

struct SyntheticRun {
  std::vector<test::SyntheticProfile> profiles;
  test::SyntheticTrace trace = test::syntheticTrace(120.0, 2700.0, 160.0);
  std::vector<std::size_t> clumps = {test::kClumpNode};
};

SyntheticRun makeRun() {
  SyntheticRun run;
  for (int k = 0; k < 40; ++k) run.profiles.push_back(test::syntheticProfile(0.5, 0.4 * k, 2.0));
  return run;
}

ReportPanelsDef panelsDef() {
  ReportPanelsDef def;
  def.width_px = kWidth;
  def.height_px = kHeight;
  def.waterDepth_m = test::kDepth_m;
  def.x_m = AxisRange{-5.0, 70.0};
  def.tension_kN = AxisRange{1.5, 4.0};
  def.time_s = AxisRange{0.0, 120.0};
  return def;
}

// Frame k of the run, with the envelope of profiles 0..k.
ReportPanelFrame frameAt(const SyntheticRun& run, int k, ProfileEnvelope& envelope) {
  envelope = {};
  for (int i = 0; i <= k; ++i) envelope.include(run.profiles[i].x_m, run.profiles[i].z_down_m);
  ReportPanelFrame frame;
  frame.time_s = 3.0 * k;
  frame.nodeX_m = run.profiles[k].x_m;
  frame.nodeZ_down_m = run.profiles[k].z_down_m;
  frame.envelopeSoFar = &envelope;
  frame.clumpNodes = run.clumps;
  frame.traceTime_s = run.trace.time_s;
  frame.traceTopTension_N = run.trace.topTension_N;
  return frame;
}

std::size_t countPixels(const std::vector<std::uint8_t>& rgba, int x0, int x1, int y0, int y1,
                        bool (*predicate)(const std::uint8_t*)) {
  std::size_t count = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      if (predicate(&rgba[static_cast<std::size_t>(y) * kStride + 4 * x])) ++count;
    }
  }
  return count;
}

bool isWhite(const std::uint8_t* p) { return p[0] == 255 && p[1] == 255 && p[2] == 255 && p[3] == 255; }
// The Okabe-Ito blue of the current profile and the trace, allowing for anti-aliasing.
bool isProfileBlue(const std::uint8_t* p) {
  return p[0] < 40 && p[1] > 90 && p[1] < 140 && p[2] > 150 && p[2] < 205 && p[3] == 255;
}

void savePng(const std::vector<std::uint8_t>& argb, const std::filesystem::path& path) {
  cairo_surface_t* surface = cairo_image_surface_create_for_data(
      const_cast<unsigned char*>(argb.data()), CAIRO_FORMAT_ARGB32, kWidth, kHeight, kStride);
  ASSERT_EQ(cairo_surface_write_to_png(surface, path.c_str()), CAIRO_STATUS_SUCCESS);
  cairo_surface_destroy(surface);
}

TEST(ReportPanels, DrawsBothPanelsIntoTheCallersRgbaBuffer) {
  const SyntheticRun run = makeRun();
  ReportPanels panels(panelsDef());
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(kStride) * kHeight, kSentinel);
  const std::size_t size = rgba.size();
  ProfileEnvelope envelope;
  panels.draw(frameAt(run, 20, envelope), rgba, kStride, PixelLayout::Rgba8);

  EXPECT_EQ(rgba.size(), size);
  for (int y = 0; y < kHeight; ++y) {  // row padding untouched
    for (int b = kWidth * 4; b < kStride; ++b) ASSERT_EQ(rgba[static_cast<std::size_t>(y) * kStride + b], kSentinel);
  }
  EXPECT_TRUE(isWhite(&rgba[0])) << "background at the top-left corner";
  const int profileBottom = static_cast<int>(0.6 * kHeight);
  const std::size_t profileBlue = countPixels(rgba, 0, kWidth, 0, profileBottom, isProfileBlue);
  const std::size_t traceBlue = countPixels(rgba, 0, kWidth, profileBottom, kHeight, isProfileBlue);
  EXPECT_GT(profileBlue, 300u) << "the rope is drawn in the profile panel";
  EXPECT_GT(traceBlue, 300u) << "the trace is drawn in the tension panel";
  const std::size_t painted =
      static_cast<std::size_t>(kWidth) * kHeight -
      countPixels(rgba, 0, kWidth, 0, kHeight, isWhite);
  EXPECT_GT(painted, 20000u);
  EXPECT_LT(painted, static_cast<std::size_t>(kWidth) * kHeight / 2) << "mostly white background";
}

TEST(ReportPanels, ArgbFramesChangeWhereTheCursorAndRopeMove) {
  const SyntheticRun run = makeRun();
  ReportPanels panels(panelsDef());
  std::vector<std::uint8_t> first(static_cast<std::size_t>(kStride) * kHeight, kSentinel);
  std::vector<std::uint8_t> second = first;
  ProfileEnvelope envelope;
  panels.draw(frameAt(run, 5, envelope), first, kStride, PixelLayout::CairoArgb32);
  panels.draw(frameAt(run, 30, envelope), second, kStride, PixelLayout::CairoArgb32);
  savePng(first, test::outputDirectory("report_panels") / "panel_frame_05.png");
  savePng(second, std::filesystem::path("output/plot_tests/report_panels") / "panel_frame_30.png");

  std::size_t changedProfile = 0;
  std::size_t changedTrace = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth * 4; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * kStride + x;
      if (first[i] != second[i]) (y < 0.6 * kHeight ? changedProfile : changedTrace)++;
    }
  }
  EXPECT_GT(changedProfile, 1000u);
  EXPECT_GT(changedTrace, 1000u);
  // Cairo's word order: the blue (0, 114, 178) of the rope appears as bytes B, G, R, A.
  bool foundBgra = false;
  for (std::size_t i = 0; i + 3 < second.size() && !foundBgra; i += 4) {
    foundBgra = second[i] == 178 && second[i + 1] == 114 && second[i + 2] == 0 && second[i + 3] == 255;
  }
  EXPECT_TRUE(foundBgra);
}

TEST(ReportPanels, SideBySideAndRejectsSmallBuffers) {
  const SyntheticRun run = makeRun();
  ReportPanelsDef def = panelsDef();
  def.width_px = 1280;
  def.height_px = 400;
  def.arrangement = PanelArrangement::SideBySide;
  def.tension_kN.reset();  // fitted to the frame
  ReportPanels panels(def);
  std::vector<std::uint8_t> small(100, 0);
  ProfileEnvelope envelope;
  EXPECT_THROW(panels.draw(frameAt(run, 3, envelope), small, 1280 * 4, PixelLayout::Rgba8),
               std::invalid_argument);
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(1280) * 4 * 400, 0);
  panels.draw(frameAt(run, 3, envelope), rgba, 1280 * 4, PixelLayout::Rgba8);
  EXPECT_EQ(rgba[3], 255);  // opaque
}

// PLplot ends the whole process on a window of no width: a video of one frame asks for a
// time axis from t to t, and a constant trace for a tension axis of no height. The panels
// must still draw (the axes widen such ranges), not take the process down.
TEST(ReportPanels, DegenerateAxesAreWidenedNotFatal) {
  const SyntheticRun run = makeRun();
  ReportPanelsDef def = panelsDef();
  def.time_s = AxisRange{300.0, 300.0};
  def.tension_kN = AxisRange{0.589, 0.589};
  ReportPanels panels(def);
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(kStride) * kHeight, kSentinel);
  ProfileEnvelope envelope;
  ReportPanelFrame frame = frameAt(run, 0, envelope);
  const double time_s[] = {300.0};
  const double tension_N[] = {589.0};
  frame.time_s = 300.0;
  frame.traceTime_s = time_s;
  frame.traceTopTension_N = tension_N;
  panels.draw(frame, rgba, kStride, PixelLayout::Rgba8);
  const int profileBottom = static_cast<int>(0.6 * kHeight);
  EXPECT_GT(countPixels(rgba, 0, kWidth, profileBottom, kHeight, [](const std::uint8_t* p) {
              return p[0] < 80 && p[1] < 80 && p[2] < 80;
            }),
            500u)
      << "the trace panel's frame, ticks and labels are drawn";
}

TEST(DrawableRange, WidensDegenerateRangesKeepingTheirDirection) {
  const AxisRange point = drawableRange({300.0, 300.0});
  EXPECT_LT(point.min, 300.0);
  EXPECT_GT(point.max, 300.0);
  EXPECT_GE(point.span(), 1.0);
  const AxisRange downward = drawableRange({60.0, 60.0 - 1e-13});  // depth axes run downward
  EXPECT_GT(downward.min, downward.max);
  EXPECT_GT(downward.span(), 1.0);
  const AxisRange infinite = drawableRange({0.0, std::numeric_limits<double>::infinity()});
  EXPECT_EQ(infinite.min, 0.0);
  EXPECT_EQ(infinite.max, 1.0);
  const AxisRange fine = drawableRange({1.0, 1.001});  // narrow but drawable: kept
  EXPECT_EQ(fine.min, 1.0);
  EXPECT_EQ(fine.max, 1.001);
  const AxisRange nan = drawableRange({std::nan(""), 2.0});
  EXPECT_EQ(nan.span(), 1.0);
}

}  // namespace
}  // namespace buoysim
