// Irregular seas (MODEL.md "Irregular seas"): the realised sea against its spectrum, the
// regular wave as a one-component sea, directional spreading, Wheeler stretching, seeds,
// records decomposed by FFT, and the batched kinematics against the plain sums.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <numeric>
#include <random>
#include <vector>

#include "analysis/spectral_density.hpp"
#include "core/sea/irregular_sea.hpp"
#include "core/sea/ocean.hpp"
#include "core/sea/wave_components.hpp"
#include "core/sea/wave_spectrum.hpp"

namespace buoysim {
namespace {

constexpr double kPi = std::numbers::pi;

WaveDef jonswapSea(double hs_m = 3.0, double tp_s = 9.0, double spreading = 0.0, int seed = 1) {
  WaveDef waves;
  waves.type = WaveType::Jonswap;
  waves.height_m = hs_m;
  waves.period_s = tp_s;
  waves.peak_enhancement = 3.3;
  waves.spreading = spreading;
  waves.seed = seed;
  waves.ramp_s = 0.0;
  return waves;
}

Ocean oceanOf(const WaveDef& waves, double speed_m_s = 0.0) {
  CurrentDef current;
  current.speed_m_s = speed_m_s;
  return Ocean(WaterDef{}, waves, current);
}

std::vector<double> elevationSeries(const Ocean& ocean, double x_m, double y_m, double duration_s, double dt_s) {
  std::vector<double> eta;
  for (double t = 0.0; t < duration_s; t += dt_s) eta.push_back(ocean.elevation_m(x_m, y_m, t));
  return eta;
}

struct Moments {
  double mean = 0, variance = 0, skewness = 0, kurtosis = 0;
};
Moments momentsOf(const std::vector<double>& x) {
  Moments m;
  const double n = static_cast<double>(x.size());
  m.mean = std::accumulate(x.begin(), x.end(), 0.0) / n;
  double m2 = 0, m3 = 0, m4 = 0;
  for (double v : x) {
    const double d = v - m.mean;
    m2 += d * d;
    m3 += d * d * d;
    m4 += d * d * d * d;
  }
  m2 /= n, m3 /= n, m4 /= n;
  m.variance = m2;
  m.skewness = m3 / std::pow(m2, 1.5);
  m.kurtosis = m4 / (m2 * m2);
  return m;
}

TEST(WaveSpectrum, JonswapPeaksAtThePeakPeriodAndGammaOneIsPiersonMoskowitz) {
  const double omegaP = 2.0 * kPi / 9.0;
  // Pierson-Moskowitz shape g^2 w^-5 exp(-1.25 (wp/w)^4), written out independently.
  for (double w : {0.4, 0.7, 1.0, 1.6}) {
    const double pm = 9.81 * 9.81 / std::pow(w, 5) * std::exp(-1.25 * std::pow(omegaP / w, 4));
    EXPECT_NEAR(jonswapShape_m2_s_rad(w, omegaP, 1.0, 9.81), pm, 1e-12 * pm);
  }
  // gamma multiplies the peak by exactly gamma.
  EXPECT_NEAR(jonswapShape_m2_s_rad(omegaP, omegaP, 3.3, 9.81), 3.3 * jonswapShape_m2_s_rad(omegaP, omegaP, 1.0, 9.81),
              1e-9);
  const WaveSpectrum spectrum = WaveSpectrum::jonswap(9.0, 3.3, 9.81);
  const FrequencyBand band = spectrum.band(0.995);
  EXPECT_LT(band.low_rad_s, omegaP);
  EXPECT_GT(band.high_rad_s, omegaP);
  const double total = spectrum.m0_m2(spectrum.support());
  EXPECT_GE(spectrum.m0_m2(band), 0.995 * total);
  EXPECT_LT(spectrum.m0_m2(band), 0.9995 * total);  // a band, not the whole support
}

TEST(IrregularSea, DiscretisedSpectrumHoldsTheSignificantHeightExactly) {
  const WaveDef waves = jonswapSea(3.0, 9.0);
  const std::vector<WaveComponent> components = seaComponents(waves, WaterDef{});
  ASSERT_EQ(components.size(), 200u);
  EXPECT_NEAR(4.0 * std::sqrt(componentsM0_m2(components)), 3.0, 1e-12);
  // Each frequency inside its own bin: all different, increasing.
  for (size_t j = 1; j < components.size(); ++j) EXPECT_GT(components[j].omega_rad_s, components[j - 1].omega_rad_s);
}

TEST(IrregularSea, RealisedSeaAtAPointMatchesTheSpectrum) {
  const Ocean ocean = oceanOf(jonswapSea(3.0, 9.0));
  const double dt_s = 0.5;
  const std::vector<double> eta = elevationSeries(ocean, 12.0, -3.0, 3.0 * 3600.0, dt_s);
  const Moments m = momentsOf(eta);
  // H_s = 4 sqrt(m0) of the realised elevation within 2 % of the target.
  EXPECT_NEAR(4.0 * std::sqrt(m.variance), 3.0, 0.02 * 3.0);
  // Gaussian: skewness 0, kurtosis 3, within a few standard errors of ~1000 waves.
  EXPECT_NEAR(m.skewness, 0.0, 0.25);
  EXPECT_NEAR(m.kurtosis, 3.0, 0.5);
  // The realised spectrum (Welch) peaks in the bin holding f_p = 1/9 Hz.
  const SpectralDensity psd = welchDensity(eta, dt_s, 1024);
  const size_t peak = static_cast<size_t>(std::max_element(psd.density.begin(), psd.density.end()) - psd.density.begin());
  const double binWidth_Hz = psd.frequency_Hz[1];
  EXPECT_NEAR(psd.frequency_Hz[peak], 1.0 / 9.0, 1.0 * binWidth_Hz);
}

TEST(IrregularSea, OneComponentIsTheRegularAiryWave) {
  WaveDef airy;
  airy.height_m = 1.2;
  airy.period_s = 8.0;
  airy.direction_deg = 30.0;
  airy.ramp_s = 15.0;
  const Ocean regular = oceanOf(airy, 0.4);
  const WaveComponent one{0.6, 2.0 * kPi / 8.0, regular.waveNumber_rad_m(), 30.0 * kPi / 180.0, 0.0};
  IrregularSea sea({one}, 60.0, 15.0, WaveKinematics::Clamp);
  for (double t : {3.0, 11.0, 47.5}) {
    for (const Vec3& p : {Vec3(0.0, 0.0, -0.5), Vec3(7.0, -4.0, 3.0), Vec3(-20.0, 11.0, 40.0), Vec3(3.0, 2.0, 60.0)}) {
      const Vec3 expected = regular.velocity_m_s(p, t) - regular.current().velocity_m_s(p.z());
      EXPECT_NEAR((sea.velocity_m_s(p, t) - expected).norm(), 0.0, 1e-12);
      EXPECT_NEAR((sea.displacement_m(p, t) - regular.displacement_m(p, t)).norm(), 0.0, 1e-12);
      EXPECT_NEAR(sea.elevation_m(p.x(), p.y(), t), regular.elevation_m(p.x(), p.y(), t), 1e-12);
    }
  }
}

// One component's motion (velocity, acceleration, dynamic pressure) is the regular Airy wave's,
// and the axis pass gives motion() point by point: exactly where the stretching is the same
// (the clamp rule on a tilted axis; Wheeler on a vertical one, whose points share one
// elevation), including points above the surface and below the bed, whose kinematic depth is
// clamped, and wherever the spacing of the points changes.
TEST(IrregularSea, MotionAlongAnAxisIsThePointsOwn) {
  WaveDef airy;
  airy.height_m = 1.2;
  airy.period_s = 8.0;
  airy.direction_deg = 30.0;
  airy.ramp_s = 15.0;
  const Ocean regular = oceanOf(airy, 0.0);
  const WaveComponent one{0.6, 2.0 * kPi / 8.0, regular.waveNumber_rad_m(), 30.0 * kPi / 180.0, 0.0};
  const IrregularSea single({one}, 60.0, 15.0, WaveKinematics::Clamp);
  for (const Vec3& p : {Vec3(1.0, 2.0, 3.0), Vec3(-5.0, 0.5, 40.0)}) {
    const IrregularSea::Motion m = single.motion(p, 11.0);
    const Ocean::WaterMotion expected = regular.waterMotion(p, 11.0);
    EXPECT_NEAR((m.velocity_m_s - expected.velocity_m_s).norm(), 0.0, 1e-12);
    EXPECT_NEAR((m.acceleration_m_s2 - expected.acceleration_m_s2).norm(), 0.0, 1e-12);
    EXPECT_NEAR(regular.density_kg_m3() * m.pressure_m2_s2, expected.dynamicPressure_Pa, 1e-8);
  }
  WaveDef storm = jonswapSea(3.0, 9.0, 8.0);
  for (WaveKinematics rule : {WaveKinematics::Clamp, WaveKinematics::Wheeler}) {
    storm.kinematics = rule;
    const Ocean ocean = oceanOf(storm, 0.0);
    const IrregularSea& sea = *ocean.irregularSea();
    for (const Vec3& keel : {Vec3(3.0, -2.0, 7.0), Vec3(3.0, -2.0, 59.0)}) {  // near the surface, at the bed
      SCOPED_TRACE(keel.z());
      const Vec3 axis = rule == WaveKinematics::Clamp ? Vec3(0.3, 0.2, -0.93).normalized() : Vec3(0.0, 0.0, -1.0);
      const double t = 41.0;
      const Vec3 pierce = keel + (keel.z() / -axis.z()) * axis;
      const double eta = sea.elevation_m(pierce.x(), pierce.y(), t);
      // From 2 m below the keel to above the surface, in runs of equal spacing (a hull's strips,
      // one of them rounded differently) between single points (faces, a cut strip).
      std::vector<double> heights = {-2.0};
      for (double step_m : {0.5, 0.5, 0.5, 0.13, 0.25, 0.25, 0.25 + 1e-15, 0.25, 0.7, 0.2, 0.2, 0.2, 0.2, 0.45, 0.05})
        heights.push_back(heights.back() + step_m);
      while (heights.back() < 12.0) heights.push_back(heights.back() + 0.5);
      std::vector<IrregularSea::Motion> along(heights.size());
      SeaAxisScratch scratch;
      sea.axisMotions(keel, axis, heights, t, eta, along, scratch);
      for (std::size_t i = 0; i < along.size(); ++i) {
        const Vec3 p = keel + heights[i] * axis;
        const IrregularSea::Motion direct = sea.motion(p, t);
        const double scale = 1.0 + direct.acceleration_m_s2.norm();
        EXPECT_NEAR((along[i].velocity_m_s - direct.velocity_m_s).norm(), 0.0, 1e-10 * scale) << "point " << i;
        EXPECT_NEAR((along[i].acceleration_m_s2 - direct.acceleration_m_s2).norm(), 0.0, 1e-10 * scale) << "point " << i;
        EXPECT_NEAR(along[i].pressure_m2_s2, direct.pressure_m2_s2, 1e-9 * (1.0 + std::abs(direct.pressure_m2_s2)))
            << "point " << i;
      }
    }
  }
}

TEST(IrregularSea, DirectionsFollowTheSpreadingFunction) {
  for (double s : {2.0, 8.0}) {
    WaveDef waves = jonswapSea(3.0, 9.0, s);
    waves.direction_deg = 40.0;
    waves.components = 4000;
    const std::vector<WaveComponent> components = seaComponents(waves, WaterDef{});
    std::complex<double> resultant = 0.0;
    for (const WaveComponent& c : components) resultant += std::polar(1.0, c.direction_rad);
    resultant /= static_cast<double>(components.size());
    // cos^{2s}(delta / 2): mean direction theta_m, mean resultant length s / (s + 1).
    EXPECT_NEAR(std::arg(resultant) * 180.0 / kPi, 40.0, 2.0) << "s = " << s;
    const double expectedLength = s / (s + 1.0);
    const double circularStd = std::sqrt(-2.0 * std::log(std::abs(resultant)));
    EXPECT_NEAR(std::abs(resultant), expectedLength, 0.02) << "s = " << s;
    EXPECT_NEAR(circularStd, std::sqrt(-2.0 * std::log(expectedLength)), 0.05) << "s = " << s;
  }
  // s = 0: long-crested, every component along theta_m.
  WaveDef longCrested = jonswapSea();
  longCrested.direction_deg = 40.0;
  for (const WaveComponent& c : seaComponents(longCrested, WaterDef{})) EXPECT_EQ(c.direction_rad, 40.0 * kPi / 180.0);
}

TEST(IrregularSea, WheelerGivesTheSurfaceTheMeanLevelsKinematics) {
  WaveDef waves = jonswapSea(3.0, 9.0);
  const Ocean wheeler = oceanOf(waves);
  waves.kinematics = WaveKinematics::Clamp;
  const Ocean clamp = oceanOf(waves);
  const IrregularSea& sea = *wheeler.irregularSea();
  // Find a crest at X = 0.
  double tCrest = 0.0, best = -1e9;
  for (double t = 0.0; t < 300.0; t += 0.05)
    if (const double eta = sea.elevation_m(0.0, 0.0, t); eta > best) best = eta, tCrest = t;
  ASSERT_GT(best, 1.0);
  const Vec3 surface(0.0, 0.0, -best);  // Z down: the crest is above the mean level
  const Vec3 linearAtMeanLevel = clamp.velocity_m_s(Vec3(0.0, 0.0, 0.0), tCrest);
  EXPECT_NEAR((wheeler.velocity_m_s(surface, tCrest) - linearAtMeanLevel).norm(), 0.0, 1e-12);
  // Below the crest Wheeler is slower than the linear field at the same depth.
  EXPECT_LT(std::abs(wheeler.velocity_m_s(Vec3(0.0, 0.0, 5.0), tCrest).x()),
            std::abs(clamp.velocity_m_s(Vec3(0.0, 0.0, 5.0), tCrest).x()));
  // At the seabed both rules agree.
  for (double t : {tCrest, 17.0, 123.4}) {
    const Vec3 bed(5.0, 2.0, 60.0);
    EXPECT_NEAR((wheeler.velocity_m_s(bed, t) - clamp.velocity_m_s(bed, t)).norm(), 0.0, 1e-14);
  }
}

TEST(IrregularSea, BatchedVelocitiesEqualThePlainSums) {
  for (WaveKinematics rule : {WaveKinematics::Wheeler, WaveKinematics::Clamp}) {
    WaveDef waves = jonswapSea(3.0, 9.0, 8.0);
    waves.kinematics = rule;
    waves.ramp_s = 20.0;
    const Ocean ocean = oceanOf(waves, 0.3);
    SeaCache cache;
    std::vector<Vec3> positions, batched(41);
    for (int i = 0; i <= 40; ++i) positions.emplace_back(30.0 - 0.7 * i, 0.2 * i, -1.0 + 1.52 * i);
    // Several times and moving nodes: the cache's anchors move, the result does not depend on them.
    for (double t : {5.0, 5.0, 5.01, 40.0, 40.3, 200.0}) {
      for (Vec3& p : positions) p += Vec3(0.031, -0.017, 0.011);
      ocean.waterVelocities_m_s(positions, t, batched, cache);
      for (size_t i = 0; i < positions.size(); ++i)
        EXPECT_NEAR((batched[i] - ocean.velocity_m_s(positions[i], t)).norm(), 0.0, 1e-12) << "node " << i << " t " << t;
    }
  }
}

TEST(IrregularSea, ElevationGridEqualsPointwiseElevation) {
  const Ocean ocean = oceanOf(jonswapSea(3.0, 9.0, 8.0));
  std::vector<double> grid(7 * 5);
  ocean.elevationGrid_m(-30.0, 3.5, 7, -10.0, 4.0, 5, 77.0, grid);
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 7; ++i)
      EXPECT_NEAR(grid[j * 7 + i], ocean.elevation_m(-30.0 + 3.5 * i, -10.0 + 4.0 * j, 77.0), 1e-12);
}

TEST(IrregularSea, OneSeedGivesOneSeaAndTwoSeedsTwo) {
  const std::vector<WaveComponent> a = seaComponents(jonswapSea(3.0, 9.0, 8.0, 7), WaterDef{});
  const std::vector<WaveComponent> b = seaComponents(jonswapSea(3.0, 9.0, 8.0, 7), WaterDef{});
  const std::vector<WaveComponent> c = seaComponents(jonswapSea(3.0, 9.0, 8.0, 8), WaterDef{});
  ASSERT_EQ(a.size(), b.size());
  int differ = 0;
  for (size_t j = 0; j < a.size(); ++j) {
    EXPECT_EQ(a[j].omega_rad_s, b[j].omega_rad_s);
    EXPECT_EQ(a[j].phase_rad, b[j].phase_rad);
    EXPECT_EQ(a[j].direction_rad, b[j].direction_rad);
    differ += a[j].phase_rad != c[j].phase_rad;
  }
  EXPECT_EQ(differ, static_cast<int>(a.size()));
  // The first draw of mt19937_64(7), by the standard's fixed sequence: omega_0 in bin 0.
  std::mt19937_64 generator(7);
  const double u = static_cast<double>(generator() >> 11) * 0x1.0p-53;
  const FrequencyBand band = componentBand(WaveSpectrum::jonswap(9.0, 3.3, 9.81), jonswapSea());
  EXPECT_EQ(a[0].omega_rad_s, band.low_rad_s + u * (band.high_rad_s - band.low_rad_s) / 200.0);
}

TEST(IrregularSea, RecordOfASinusoidIsThatRegularWave) {
  // 0.8 m, 10 s, 30 periods sampled at 0.25 s, starting at t = 5 s with a phase.
  WaveDef waves;
  waves.type = WaveType::Record;
  waves.ramp_s = 0.0;
  waves.kinematics = WaveKinematics::Clamp;  // the regular wave's rule
  const double omega = 2.0 * kPi / 10.0;
  for (int n = 0; n < 1200; ++n) {
    const double t = 5.0 + 0.25 * n;
    waves.record.time_s.push_back(t);
    waves.record.elevation_m.push_back(0.3 + 0.4 * std::cos(omega * (t - 5.0) - 0.7));
  }
  const std::vector<WaveComponent> components = seaComponents(waves, WaterDef{});
  ASSERT_EQ(components.size(), 1u);
  EXPECT_NEAR(components[0].amplitude_m, 0.4, 1e-12);
  EXPECT_NEAR(components[0].omega_rad_s, omega, 1e-12);
  const Ocean sea = oceanOf(waves);
  WaveDef airy;
  airy.height_m = 0.8;
  airy.period_s = 10.0;
  airy.ramp_s = 0.0;
  const Ocean regular = oceanOf(airy);
  // The regular wave delayed by the phase: eta = 0.4 cos(-omega t + 0.7) at X = 0.
  const double delay_s = 0.7 / omega;
  for (double t : {3.3, 41.0, 250.0}) {
    EXPECT_NEAR(sea.elevation_m(0.0, 0.0, t), 0.4 * std::cos(omega * t - 0.7), 1e-12);
    EXPECT_NEAR((sea.velocity_m_s(Vec3(4.0, 0.0, 10.0), t) - regular.velocity_m_s(Vec3(4.0, 0.0, 10.0), t - delay_s)).norm(),
                0.0, 1e-12);
  }
}

}  // namespace
}  // namespace buoysim
