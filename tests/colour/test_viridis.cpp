// The shared viridis map: its known ends, one table behind both forms, lightness that rises
// monotonically, and an interpolation without jumps.
#include <gtest/gtest.h>

#include <cmath>

#include "colour/viridis.hpp"

namespace buoysim {
namespace {

// CIE L* (0 black .. 100 white) of an sRGB colour with components in [0, 1].
double lightness(const RgbUnit& c) {
  const auto linear = [](double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
  const double luminance = 0.2126 * linear(c[0]) + 0.7152 * linear(c[1]) + 0.0722 * linear(c[2]);
  const double f = luminance > 216.0 / 24389.0 ? std::cbrt(luminance) : (24389.0 / 27.0 * luminance + 16.0) / 116.0;
  return 116.0 * f - 16.0;
}

RgbUnit unit(const Rgb255& c) {
  return {static_cast<float>(c[0] / 255.0), static_cast<float>(c[1] / 255.0), static_cast<float>(c[2] / 255.0)};
}

TEST(Viridis, EndsAreViridisDarkPurpleAndYellow) {
  EXPECT_EQ(viridisRgb255(0.0), (Rgb255{0x44, 0x01, 0x54}));
  EXPECT_EQ(viridisRgb255(1.0), (Rgb255{0xFD, 0xE7, 0x25}));
  const RgbUnit low = viridisRgbUnit(0.0), high = viridisRgbUnit(1.0);
  EXPECT_FLOAT_EQ(low[0], 0.267004f);
  EXPECT_FLOAT_EQ(low[1], 0.004874f);
  EXPECT_FLOAT_EQ(low[2], 0.329415f);
  EXPECT_FLOAT_EQ(high[0], 0.993248f);
  EXPECT_FLOAT_EQ(high[1], 0.906157f);
  EXPECT_FLOAT_EQ(high[2], 0.143936f);
}

TEST(Viridis, OutOfRangeAndNanAreClamped) {
  EXPECT_EQ(viridisRgbUnit(-1.0), viridisRgbUnit(0.0));
  EXPECT_EQ(viridisRgbUnit(2.0), viridisRgbUnit(1.0));
  EXPECT_EQ(viridisRgbUnit(std::nan("")), viridisRgbUnit(0.0));
  EXPECT_EQ(viridisRgb255(-1.0), viridisRgb255(0.0));
  EXPECT_EQ(viridisRgb255(2.0), viridisRgb255(1.0));
  EXPECT_EQ(viridisRgb255(std::nan("")), viridisRgb255(0.0));
}

TEST(Viridis, EightBitStopsAreTheSamplesRounded) {
  for (int k = 0; k <= 8; ++k) {
    const RgbUnit sample = viridisRgbUnit(k / 8.0);
    const Rgb255 stop = viridisRgb255(k / 8.0);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(stop[i], std::lround(255.0 * sample[i])) << "stop " << k << " component " << i;
  }
  // Between the stops the two forms differ only by the rounding.
  for (int i = 0; i <= 1000; ++i) {
    const RgbUnit exact = viridisRgbUnit(i / 1000.0);
    const Rgb255 rounded = viridisRgb255(i / 1000.0);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(rounded[j], 255.0 * exact[j], 1.0) << "at " << i / 1000.0;
  }
}

TEST(Viridis, LightnessRisesMonotonically) {
  double previous = -1.0;
  for (int i = 0; i <= 800; ++i) {
    const double lStar = lightness(viridisRgbUnit(i / 800.0));
    EXPECT_GT(lStar, previous) << "at " << i / 800.0;
    previous = lStar;
  }
  // The 8-bit form rises too, on steps (L* about 1.2) larger than its rounding (about 0.1:
  // on a finer grid one component may round up before another rounds down).
  previous = -1.0;
  for (int i = 0; i <= 64; ++i) {
    const double lStar = lightness(unit(viridisRgb255(i / 64.0)));
    EXPECT_GT(lStar, previous) << "at " << i / 64.0;
    previous = lStar;
  }
  // Viridis spans most of the lightness range: L* about 16 to 92.
  EXPECT_NEAR(lightness(viridisRgbUnit(0.0)), 16.0, 2.0);
  EXPECT_NEAR(lightness(viridisRgbUnit(1.0)), 92.0, 2.0);
}

TEST(Viridis, InterpolationIsContinuousAndLinearBetweenStops) {
  // No jumps: across each stop and along the whole map, a small step in s moves the colour
  // by a small amount.
  for (int k = 1; k < 8; ++k) {
    const RgbUnit before = viridisRgbUnit(k / 8.0 - 1e-9), after = viridisRgbUnit(k / 8.0 + 1e-9);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(before[j], after[j], 1e-6f) << "stop " << k;
  }
  for (int i = 0; i < 1000; ++i) {
    const RgbUnit a = viridisRgbUnit(i / 1000.0), b = viridisRgbUnit((i + 1) / 1000.0);
    for (int j = 0; j < 3; ++j) EXPECT_LT(std::abs(a[j] - b[j]), 0.01f) << "at " << i / 1000.0;
  }
  // Half-way between two stops is their mean.
  for (int k = 0; k < 8; ++k) {
    const RgbUnit low = viridisRgbUnit(k / 8.0), high = viridisRgbUnit((k + 1) / 8.0);
    const RgbUnit middle = viridisRgbUnit((k + 0.5) / 8.0);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(middle[j], 0.5f * (low[j] + high[j]), 1e-6f) << "stop " << k;
  }
}

}  // namespace
}  // namespace buoysim
