// The tension colour map: viridis' ends, its monotone brightness, and round ticks.
#include <gtest/gtest.h>

#include "pixel_checks.hpp"
#include "render/colormap.hpp"

namespace buoysim {
namespace {

TEST(Colormap, ViridisRunsFromDarkPurpleToYellow) {
  const Eigen::Vector3f low = viridis(0.0), high = viridis(1.0);
  EXPECT_NEAR(low.x(), 0.267f, 1e-3f);
  EXPECT_NEAR(low.z(), 0.329f, 1e-3f);
  EXPECT_NEAR(high.x(), 0.993f, 1e-3f);
  EXPECT_NEAR(high.y(), 0.906f, 1e-3f);
  EXPECT_EQ(viridis(-1.0), low);
  EXPECT_EQ(viridis(2.0), high);
}

TEST(Colormap, BrightnessGrowsMonotonically) {
  double previous = -1.0;
  for (int i = 0; i <= 100; ++i) {
    const double luminance = test::toRgb(viridis(i / 100.0)).luminance();
    EXPECT_GT(luminance, previous) << "at " << i / 100.0;
    previous = luminance;
  }
}

TEST(Colormap, ScaleNormalisesAndClamps) {
  const TensionScale scale{200.0, 1200.0};
  EXPECT_DOUBLE_EQ(scale.normalised(700.0), 0.5);
  EXPECT_DOUBLE_EQ(scale.normalised(0.0), 0.0);
  EXPECT_DOUBLE_EQ(scale.normalised(5000.0), 1.0);
}

TEST(Colormap, TicksAreRoundAndInside) {
  const TensionScale scale{0.0, 1000.0};
  EXPECT_EQ(scale.ticks_N(5), (std::vector<double>{0, 200, 400, 600, 800, 1000}));
  const TensionScale odd{130.0, 970.0};
  for (const double tick : odd.ticks_N(5)) {
    EXPECT_GE(tick, 130.0);
    EXPECT_LE(tick, 970.0);
    EXPECT_DOUBLE_EQ(std::fmod(tick, 200.0), 0.0);
  }
}

TEST(Colormap, AutomaticScaleLeavesHeadroomAndIsRound) {
  const TensionScale scale = TensionScale::automatic(612.0);
  EXPECT_EQ(scale.min_N, 0.0);
  EXPECT_GE(scale.max_N, 1.5 * 612.0);
  EXPECT_LE(scale.max_N, 2.5 * 612.0);
  EXPECT_DOUBLE_EQ(std::fmod(scale.max_N, 100.0), 0.0);
}

}  // namespace
}  // namespace buoysim
