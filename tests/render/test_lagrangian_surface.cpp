// The Lagrangian reading of the sea's waves, against the Ocean's own particle displacements
// (core/sea, eq. 32) and a Gerstner wave solved point by point: the labels' samples, their
// strain, the inversion to fixed points and the mean level the picture puts back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/lagrangian_surface.hpp"
#include "render/surface_field.hpp"
#include "render_fixtures.hpp"

namespace buoysim {
namespace {

// Labels finer than the storm's shortest waves (7 m) need: every wave takes part, and
// central differences resolve them (to a percent of the Jacobian's deviation from 1).
TEST(LagrangianSurface, SamplesAreTheOceansParticleDisplacements) {
  const Model model(test::stormModelDef());
  const SurfaceField field = oceanSurface(model.ocean);
  const int size = 64;
  const double spacing_m = 0.25;
  const Eigen::Vector2d origin_m(30.0, -8.0);
  const LagrangianSurface surface(field.waves, origin_m, spacing_m, size);
  ASSERT_EQ(surface.sampledWaves(), 200);
  EXPECT_EQ(surface.unresolvedSlopeVariance(), 0.0);
  LagrangianSamples samples;
  std::vector<float> jacobians;
  for (const double t_s : {12.0, 143.7}) {  // in the ramp and after it
    surface.sample(t_s, field.rampFactor(t_s), samples);
    surface.jacobians(samples, jacobians);
    for (const auto& [i, j] : {std::pair{0, 0}, {5, 17}, {63, 63}, {11, 2}, {40, 33}}) {
      const std::size_t k = static_cast<std::size_t>(j * size + i);
      const double x_m = origin_m.x() + spacing_m * i, y_m = origin_m.y() + spacing_m * j;
      const Vec3 displacement = model.ocean.displacement_m(Vec3(x_m, y_m, 0.0), t_s);
      EXPECT_NEAR(samples.eta_m[k], model.ocean.elevation_m(x_m, y_m, t_s), 2e-5) << "label " << i << ", " << j;
      EXPECT_NEAR(samples.eta_m[k], -displacement.z(), 2e-5);
      EXPECT_NEAR(samples.xiX_m[k], displacement.x(), 2e-5);
      EXPECT_NEAR(samples.xiY_m[k], displacement.y(), 2e-5);
      // The Jacobian against the Ocean's displacements' own derivatives (differences over a
      // millimetre); the grid's edges differ one-sidedly over a whole label.
      const double h = 1e-3;
      const auto xi = [&](double dx, double dy) { return model.ocean.displacement_m(Vec3(x_m + dx, y_m + dy, 0.0), t_s); };
      const double xx = (xi(h, 0).x() - xi(-h, 0).x()) / (2 * h), xy = (xi(0, h).x() - xi(0, -h).x()) / (2 * h);
      const double yx = (xi(h, 0).y() - xi(-h, 0).y()) / (2 * h), yy = (xi(0, h).y() - xi(0, -h).y()) / (2 * h);
      const bool edge = i == 0 || j == 0 || i == size - 1 || j == size - 1;
      EXPECT_NEAR(jacobians[k], (1.0 + xx) * (1.0 + yy) - xy * yx, edge ? 0.03 : 0.004) << "label " << i << ", " << j;
    }
  }
}

// A steep long-crested wave towards 45 degrees: the surface's Jacobian is exactly
// 1 - k a coth(kh) cos psi (the displacement's gradient has rank one), whose cross terms the
// differences must carry.
TEST(LagrangianSurface, TheJacobianOfAnObliqueWave) {
  const double a = 1.5, k = 2.0 * std::numbers::pi / 40.0, omega = 1.24, t_s = 7.0, coth = 1.0 / std::tanh(k * 30.0);
  const double kx = k / std::sqrt(2.0), ky = kx;
  const std::vector<SurfaceWave> waves{{a, kx, ky, omega, 0.3, coth}};
  const int size = 96;
  const double spacing_m = 0.5;
  const LagrangianSurface surface(waves, Eigen::Vector2d::Zero(), spacing_m, size);
  LagrangianSamples samples;
  surface.sample(t_s, 1.0, samples);
  std::vector<float> jacobians;
  surface.jacobians(samples, jacobians);
  double lowest = 1.0;
  for (int j = 1; j + 1 < size; j += 5) {
    for (int i = 1; i + 1 < size; i += 3) {
      const double psi = kx * spacing_m * i + ky * spacing_m * j - omega * t_s + 0.3;
      const double expected = 1.0 - k * a * coth * std::cos(psi);
      EXPECT_NEAR(jacobians[static_cast<std::size_t>(j * size + i)], expected, 0.002) << "label " << i << ", " << j;
      lowest = std::min(lowest, expected);
    }
  }
  EXPECT_LT(lowest, 0.8) << "steep enough that the cross terms count";
}

// Waves shorter than four labels are left to the shading, their slopes' variance counted.
TEST(LagrangianSurface, WavesTooShortForTheGridGoToTheRoughness) {
  const Model model(test::stormModelDef());
  const SurfaceField field = oceanSurface(model.ocean);
  const double spacing_m = 4.0;
  const LagrangianSurface surface(field.waves, Eigen::Vector2d::Zero(), spacing_m, 16);
  double unresolved = 0.0;
  int resolved = 0;
  for (const SurfaceWave& wave : field.waves) {
    const double k = std::hypot(wave.kx_rad_m, wave.ky_rad_m);
    if (2.0 * std::numbers::pi / k < 4.0 * spacing_m)
      unresolved += 0.5 * wave.amplitude_m * wave.amplitude_m * k * k;
    else
      ++resolved;
  }
  EXPECT_EQ(surface.sampledWaves(), resolved);
  EXPECT_GT(resolved, 100);
  EXPECT_LT(resolved, 200);
  EXPECT_NEAR(surface.unresolvedSlopeVariance(), unresolved, 1e-12);
}

// A Gerstner wave drawn at fixed points (test::gerstnerElevation_m). Crests are sharper and
// troughs wider than the linear wave's, and the mean level lies k a^2 coth(kh) / 2 low.
TEST(LagrangianSurface, InvertedToFixedPointsItIsGerstnersWave) {
  const double a = 2.0, wavelength_m = 40.0, k = 2.0 * std::numbers::pi / wavelength_m, omega = 1.24, t_s = 3.1;
  const double coth = 1.0 / std::tanh(k * 30.0);
  const std::vector<SurfaceWave> waves{{a, k, 0.0, omega, 0.0, coth}};
  const int size = 128;
  const double spacing_m = 0.5;
  const LagrangianSurface surface(waves, Eigen::Vector2d::Zero(), spacing_m, size);
  LagrangianSamples samples;
  surface.sample(t_s, 1.0, samples);
  std::vector<float> drawn, carried;
  const std::vector<float> labelRows = [&] {  // each label's row index, carried to the fixed points
    std::vector<float> rows(static_cast<std::size_t>(size * size));
    for (int label = 0; label < size * size; ++label) rows[static_cast<std::size_t>(label)] = static_cast<float>(label / size);
    return rows;
  }();
  surface.atFixedPoints(samples, labelRows, drawn, carried);
  double sum_m = 0.0;
  int count = 0;
  // One whole wavelength (80 labels of 0.5 m), clear of the grid's edges.
  for (int i = 16; i < 96; ++i) {
    const double x_m = spacing_m * i;
    const double expected_m = test::gerstnerElevation_m(a, k, omega, coth, x_m, t_s);
    const std::size_t p = static_cast<std::size_t>(40 * size + i);  // a row of points; the wave runs along X
    const double drawn_m = drawn[p];
    EXPECT_NEAR(carried[p], 40.0f, 1e-4f) << "no displacement across the crests";
    EXPECT_NEAR(drawn_m, expected_m, 0.01 * a) << "at X = " << x_m;
    sum_m += drawn_m;
    ++count;
  }
  EXPECT_NEAR(surface.meanLevelOffset_m(), 0.5 * k * a * a * coth, 1e-12);
  EXPECT_NEAR(sum_m / count, -surface.meanLevelOffset_m(), 0.05 * surface.meanLevelOffset_m());
}

}  // namespace
}  // namespace buoysim
