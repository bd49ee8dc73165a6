// The tension colour map: viridis' ends, its monotone brightness, round ticks, and the scale
// that holds the largest tension shown.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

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

// The round numbers a colour bar may end at, written out: 1, 2, 2.5 and 5 x 10^k N.
std::vector<double> barTops_N() {
  std::vector<double> tops;
  for (double decade = 1.0; decade <= 1e7; decade *= 10.0)
    for (const double factor : {1.0, 2.0, 2.5, 5.0}) tops.push_back(factor * decade);
  return tops;
}

// From 0 to the first of those at or above the largest tension (10 N at least): the bar holds
// every tension drawn and ends at the next round number, not one further.
TEST(Colormap, CoveringScaleEndsAtTheNextRoundNumberAtOrAboveTheLargestTension) {
  const std::vector<double> tops = barTops_N();
  for (const double largest_N : {0.0, 3.0, 10.0, 10.5, 612.0, 1000.0, 1001.0, 1834.2, 1990.0, 2000.0, 2400.0,
                                 2500.0, 2600.0, 4999.0, 5000.5, 11873.0, 98765.0}) {
    const TensionScale scale = TensionScale::covering(largest_N);
    const double expected_N = *std::find_if(tops.begin(), tops.end(),
                                            [&](double top_N) { return top_N >= std::max(largest_N, 10.0); });
    EXPECT_EQ(scale.min_N, 0.0);
    EXPECT_EQ(scale.max_N, expected_N) << "largest " << largest_N << " N";
  }
}

}  // namespace
}  // namespace buoysim
