// Airy waves (eq. 31-32): dispersion limits, phase of elevation and particle velocity.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/sea/ocean.hpp"

namespace buoysim {
namespace {

constexpr double kG = 9.81;

TEST(Dispersion, DeepWaterLimitIsOmegaSquaredOverG) {
  const double omega = 2.0 * std::numbers::pi / 4.0;  // 4 s waves, L ~ 25 m, in 500 m of water
  EXPECT_NEAR(solveDispersion(omega, 500.0, kG), omega * omega / kG, 1e-12);
}

TEST(Dispersion, ShallowWaterLimitIsOmegaOverSqrtGh) {
  const double omega = 2.0 * std::numbers::pi / 200.0;  // 200 s waves in 5 m: kh ~ 0.02
  const double depth = 5.0;
  const double shallowK = omega / std::sqrt(kG * depth);
  const double k = solveDispersion(omega, depth, kG);
  // Next term of the expansion: k = k0 (1 + (k0 h)^2 / 6 + ...).
  EXPECT_NEAR(k, shallowK * (1.0 + std::pow(shallowK * depth, 2) / 6.0), 1e-6 * shallowK);
}

TEST(Dispersion, SatisfiesTheRelationAtIntermediateDepth) {
  const double omega = 2.0 * std::numbers::pi / 10.0;
  const double k = solveDispersion(omega, 60.0, kG);
  EXPECT_NEAR(kG * k * std::tanh(k * 60.0), omega * omega, 1e-12);
  EXPECT_GT(k, omega * omega / kG);  // finite depth shortens the wave
}

Ocean paperOcean(double ramp_s = 0.0) {
  WaveDef waves;
  waves.height_m = 1.0;
  waves.period_s = 10.0;
  waves.ramp_s = ramp_s;
  CurrentDef current;
  current.speed_m_s = 0.0;
  return Ocean(WaterDef{}, waves, current);
}

TEST(AiryWave, FlowUnderACrestMovesWithTheWave) {
  const Ocean ocean = paperOcean();
  const double t = 3.0;
  const double crestX = ocean.angularFrequency_rad_s() * t / ocean.waveNumber_rad_m();  // phase 0
  EXPECT_NEAR(ocean.elevation_m(crestX, 0.0, t), 0.5, 1e-12);
  EXPECT_GT(ocean.velocity_m_s(Vec3(crestX, 0.0, 0.0), t).x(), 0.0);
  const double troughX = crestX + 0.5 * ocean.wavelength_m();
  EXPECT_NEAR(ocean.elevation_m(troughX, 0.0, t), -0.5, 1e-12);
  EXPECT_LT(ocean.velocity_m_s(Vec3(troughX, 0.0, 0.0), t).x(), 0.0);
}

TEST(AiryWave, SurfaceVerticalVelocityIsTheRateOfElevation) {
  const Ocean ocean = paperOcean();
  const double x = 17.0, t = 4.2, dt = 1e-5;
  const double rising_m_s = (ocean.elevation_m(x, 0.0, t + dt) - ocean.elevation_m(x, 0.0, t - dt)) / (2 * dt);
  EXPECT_NEAR(-ocean.velocity_m_s(Vec3(x, 0.0, 0.0), t).z(), rising_m_s, 1e-8);  // Z is down
}

TEST(AiryWave, VelocityIsTheRateOfParticleDisplacement) {
  const Ocean ocean = paperOcean();
  const double x = -30.0, z = 12.0, t = 7.7, dt = 1e-5;
  const Vec3 before = ocean.displacement_m(Vec3(x, 0.0, z), t - dt);
  const Vec3 after = ocean.displacement_m(Vec3(x, 0.0, z), t + dt);
  const Vec3 velocity = ocean.velocity_m_s(Vec3(x, 0.0, z), t);
  EXPECT_NEAR(velocity.x(), (after.x() - before.x()) / (2 * dt), 1e-8);
  EXPECT_NEAR(velocity.z(), (after.z() - before.z()) / (2 * dt), 1e-8);
  // At the surface the vertical displacement is minus the elevation (Z down).
  EXPECT_NEAR(ocean.displacement_m(Vec3(x, 0.0, 0.0), t).z(), -ocean.elevation_m(x, 0.0, t), 1e-12);
}

TEST(AiryWave, MotionDecaysWithDepthAndVerticalMotionVanishesAtTheSeabed) {
  const Ocean ocean = paperOcean();
  const double x = 5.0, t = 1.3;
  EXPECT_LT(std::abs(ocean.displacement_m(Vec3(x, 0.0, 30.0), t).x()), std::abs(ocean.displacement_m(Vec3(x, 0.0, 0.0), t).x()));
  EXPECT_NEAR(ocean.displacement_m(Vec3(x, 0.0, 60.0), t).z(), 0.0, 1e-12);
  EXPECT_NEAR(ocean.velocity_m_s(Vec3(x, 0.0, 60.0), t).z(), 0.0, 1e-12);
  // Above the mean level the kinematics are those at Z = 0 (no extrapolation).
  EXPECT_EQ(ocean.velocity_m_s(Vec3(x, 0.0, -0.3), t).x(), ocean.velocity_m_s(Vec3(x, 0.0, 0.0), t).x());
}

TEST(AiryWave, RampStartsFromCalmAndReachesFullAmplitude) {
  const Ocean ocean = paperOcean(20.0);
  EXPECT_EQ(ocean.amplitude_m(0.0), 0.0);
  EXPECT_NEAR(ocean.amplitude_m(10.0), 0.25, 1e-12);
  EXPECT_EQ(ocean.amplitude_m(20.0), 0.5);
  EXPECT_EQ(ocean.amplitude_m(300.0), 0.5);
}

TEST(AiryWave, CurrentIsUniformAndCalmOceanHasOnlyCurrent) {
  WaveDef waves;
  CurrentDef current;
  current.speed_m_s = 0.7;
  const Ocean calm = Ocean(WaterDef{}, waves, current).withoutWaves();
  const Vec3 v = calm.velocity_m_s(Vec3(3.0, 0.0, 40.0), 99.0);
  EXPECT_EQ(v.x(), 0.7);
  EXPECT_EQ(v.z(), 0.0);
  EXPECT_EQ(calm.elevation_m(3.0, 0.0, 99.0), 0.0);
}

}  // namespace
}  // namespace buoysim

namespace buoysim {
namespace {

TEST(AiryWave, TravelsTowardsItsDirection) {
  WaveDef waves;
  waves.ramp_s = 0.0;
  waves.direction_deg = 60.0;
  CurrentDef still;
  still.speed_m_s = 0.0;
  const Ocean ocean(WaterDef{}, waves, still);
  const Vec3 heading(std::cos(std::numbers::pi / 3), std::sin(std::numbers::pi / 3), 0.0);
  const double t = 2.0;
  const double crest_m = ocean.angularFrequency_rad_s() * t / ocean.waveNumber_rad_m();  // along the heading
  const Vec3 crest = crest_m * heading;
  EXPECT_NEAR(ocean.elevation_m(crest.x(), crest.y(), t), 0.5, 1e-12);
  // Along the crest line (perpendicular to the heading) the elevation is the same.
  const Vec3 along = crest + 37.0 * Vec3(-heading.y(), heading.x(), 0.0);
  EXPECT_NEAR(ocean.elevation_m(along.x(), along.y(), t), 0.5, 1e-12);
  // Under the crest the flow runs with the wave.
  const Vec3 flow = ocean.velocity_m_s(crest, t);
  EXPECT_GT(flow.dot(heading), 0.0);
  EXPECT_NEAR(flow.x() * heading.y() - flow.y() * heading.x(), 0.0, 1e-12);
}

TEST(CurrentProfile, PowerLawFallsToZeroAtTheSeabed) {
  CurrentDef def;
  def.profile = CurrentProfileType::Power;
  def.speed_m_s = 0.8;
  def.direction_deg = 90.0;
  const CurrentProfile profile(def, 60.0);
  EXPECT_NEAR(profile.speed_m_s(0.0), 0.8, 1e-15);
  EXPECT_NEAR(profile.speed_m_s(30.0), 0.8 * std::pow(0.5, 1.0 / 7.0), 1e-15);
  EXPECT_EQ(profile.speed_m_s(60.0), 0.0);
  EXPECT_NEAR(profile.speed_m_s(-1.0), 0.8, 1e-15);  // above the mean level: the surface value
  EXPECT_NEAR(profile.velocity_m_s(10.0).y(), profile.speed_m_s(10.0), 1e-15);
  EXPECT_TRUE(profile.hasOneDirection());
}

TEST(CurrentProfile, TableInterpolatesInDepthAndTurnsTheShortWay) {
  CurrentDef def;
  def.profile = CurrentProfileType::Table;
  def.table = {{10.0, 1.0, 350.0}, {30.0, 0.5, 10.0}};
  const CurrentProfile profile(def, 60.0);
  EXPECT_FALSE(profile.hasOneDirection());
  const Vec3 middle = profile.velocity_m_s(20.0);  // speed 0.75 towards 0 deg, not 180
  EXPECT_NEAR(middle.x(), 0.75, 1e-12);
  EXPECT_NEAR(middle.y(), 0.0, 1e-12);
  const Vec3 above = profile.velocity_m_s(0.0), below = profile.velocity_m_s(55.0);  // held beyond the ends
  EXPECT_NEAR(above.norm(), 1.0, 1e-12);
  EXPECT_NEAR(std::atan2(above.y(), above.x()) * 180.0 / std::numbers::pi, -10.0, 1e-9);
  EXPECT_NEAR(below.norm(), 0.5, 1e-12);
  EXPECT_NEAR(std::atan2(below.y(), below.x()) * 180.0 / std::numbers::pi, 10.0, 1e-9);
}

}  // namespace
}  // namespace buoysim
