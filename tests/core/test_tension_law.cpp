// Tension laws (eq. 3-14): virgin curve, elastic reload line, slack, hysteresis memory.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/line/tension_law.hpp"

namespace buoysim {
namespace {

constexpr double kBreaking_N = 1.0e5;
const ElementLaw kRope{TensionLaw::Synthetic, kBreaking_N, 0.0};

double tensionWithMemory(double strain, double& maxStrain) {
  const double tension = stiffnessTension(kRope, strain, maxStrain).tension_N;
  maxStrain = std::max(maxStrain, strain);  // the accepted-step update
  return tension;
}

TEST(LinearLaw, IsHookeanInTensionAndCarriesNoCompression) {
  const ElementLaw wire{TensionLaw::Linear, 0.0, 2.0e6};
  EXPECT_DOUBLE_EQ(stiffnessTension(wire, 0.01, 0.0).tension_N, 2.0e4);
  EXPECT_TRUE(stiffnessTension(wire, 0.01, 0.0).taut);
  EXPECT_EQ(stiffnessTension(wire, -0.01, 0.0).tension_N, 0.0);
  EXPECT_FALSE(stiffnessTension(wire, -0.01, 0.0).taut);
}

TEST(SyntheticLaw, VirginCurveMatchesEq9) {
  const double e = 0.05;
  const double expected = kBreaking_N * (-201.478 * std::pow(e, 5) + 185.189 * std::pow(e, 4) -
                                         74.730 * std::pow(e, 3) + 20.0 * e * e + 0.6122 * e);
  EXPECT_NEAR(synthetic::virginTension_N(e, kBreaking_N), expected, 1e-9 * kBreaking_N);
  EXPECT_EQ(synthetic::virginTension_N(-0.01, kBreaking_N), 0.0);
  // Monotonic well past breaking (the fit is continued linearly beyond its range).
  double previous = 0.0;
  for (double strain = 0.001; strain < 0.5; strain += 0.001) {
    const double tension = synthetic::virginTension_N(strain, kBreaking_N);
    EXPECT_GT(tension, previous) << "at strain " << strain;
    previous = tension;
  }
}

TEST(SyntheticLaw, UnloadAndReloadFollowTheElasticLine) {
  double maxStrain = 0.0;
  for (double e = 0.0; e <= 0.08; e += 0.001) tensionWithMemory(e, maxStrain);  // first loading
  const double peakStrain = maxStrain;
  const double peak_N = synthetic::virginTension_N(peakStrain, kBreaking_N);
  const double permanent = synthetic::permanentStrain(peakStrain, kBreaking_N);
  for (double e : {0.079, 0.075, 0.07, 0.075, 0.079}) {  // unload, then reload below the peak
    const double expected = synthetic::kElasticSlope * kBreaking_N * (e - permanent);
    EXPECT_NEAR(tensionWithMemory(e, maxStrain), expected, 1e-9 * kBreaking_N) << "strain " << e;
  }
  EXPECT_EQ(maxStrain, peakStrain);  // the memory did not move below the peak
  // The line meets the virgin curve at the peak, and loading beyond it is virgin again.
  EXPECT_NEAR(synthetic::kElasticSlope * kBreaking_N * (peakStrain - permanent), peak_N, 1e-9 * kBreaking_N);
  EXPECT_NEAR(tensionWithMemory(0.09, maxStrain), synthetic::virginTension_N(0.09, kBreaking_N), 1e-9);
}

TEST(SyntheticLaw, SlackBelowThePermanentStrain) {
  const double peakStrain = 0.06;
  const double permanent = synthetic::permanentStrain(peakStrain, kBreaking_N);
  EXPECT_GT(permanent, 0.0);
  EXPECT_LT(permanent, peakStrain);
  const StiffnessTension slack = stiffnessTension(kRope, permanent - 1e-6, peakStrain);
  EXPECT_EQ(slack.tension_N, 0.0);
  EXPECT_FALSE(slack.taut);
  // Damping cannot pull on a slack element either.
  EXPECT_EQ(elementTension_N(slack, 1000.0, 5.0, DampingActs::WhileTaut), 0.0);
  EXPECT_TRUE(stiffnessTension(kRope, permanent + 1e-6, peakStrain).taut);
}

TEST(SyntheticLaw, HysteresisLoopDissipatesEnergy) {
  // Load on the virgin curve to the peak, unload along the elastic line: the work put in
  // exceeds the work returned, by the area between the curves.
  const double peakStrain = 0.07;
  const int steps = 20000;
  double maxStrain = 0.0, workIn = 0.0, workOut = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double e = peakStrain * (k + 0.5) / steps;
    workIn += tensionWithMemory(e, maxStrain) * peakStrain / steps;
  }
  maxStrain = peakStrain;
  for (int k = 0; k < steps; ++k) {
    const double e = peakStrain * (k + 0.5) / steps;
    workOut += tensionWithMemory(e, maxStrain) * peakStrain / steps;
  }
  const double permanent = synthetic::permanentStrain(peakStrain, kBreaking_N);
  const double elasticArea = 0.5 * synthetic::virginTension_N(peakStrain, kBreaking_N) * (peakStrain - permanent);
  EXPECT_NEAR(workOut, elasticArea, 1e-4 * elasticArea);
  EXPECT_GT(workIn - workOut, 0.1 * workIn);  // a substantial loop
}

TEST(SyntheticLaw, ContinuityPermanentStrainAgreesWithEq4AtWorkingLoads) {
  // MODEL.md: eq. 4 gives a permanent strain 1.8-2.8e-3 larger for T between 0.1 and 0.3 B_s.
  for (double load = 0.10; load <= 0.30001; load += 0.02) {
    // The strain at which the virgin curve reaches this load.
    double lo = 0.0, hi = 0.3;
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      (synthetic::virginTension_N(mid, kBreaking_N) < load * kBreaking_N ? lo : hi) = mid;
    }
    const double continuity = synthetic::permanentStrain(lo, kBreaking_N);
    const double eq4 = synthetic::permanentStrainEq4(load * kBreaking_N, kBreaking_N);
    EXPECT_LT(std::abs(eq4 - continuity), 3e-3) << "at T = " << load << " B_s";
    EXPECT_GT(eq4, continuity) << "eq. 4 lies above the continuity value at T = " << load << " B_s";
  }
}

TEST(SyntheticLaw, Eq4IsInconsistentAtLowLoads) {
  // Eq. 4 never falls below 0.0107, so below T ~ 0.05 B_s its permanent strain exceeds the
  // largest strain reached: the elastic line through it would not meet the virgin curve. This
  // is why the project defines the permanent strain by continuity instead (MODEL.md).
  const double smallStrain = 0.01;
  const double load_N = synthetic::virginTension_N(smallStrain, kBreaking_N);
  EXPECT_LT(load_N, 0.05 * kBreaking_N);
  EXPECT_GT(synthetic::permanentStrainEq4(load_N, kBreaking_N), smallStrain);
  EXPECT_LT(synthetic::permanentStrain(smallStrain, kBreaking_N), smallStrain);
}

TEST(InternalDamping, AddsToStiffnessAndNeverPushes) {
  const StiffnessTension taut{500.0, true};
  EXPECT_DOUBLE_EQ(elementTension_N(taut, 1000.0, 0.2, DampingActs::WhileTaut), 700.0);  // eq. 14
  EXPECT_DOUBLE_EQ(elementTension_N(taut, 1000.0, -2.0, DampingActs::WhileTaut), 0.0);   // no compression
}

// Damping at every strain (as MoorDyn's): a slack element that lengthens pulls with C_D times its
// strain rate, one that shortens carries nothing (the line never pushes), and the tension is
// continuous where an element goes taut, where the paper's law jumps by C_D times the rate.
TEST(InternalDamping, ActingAtEveryStrainPullsWhileSlackAndNeverPushes) {
  const StiffnessTension taut{500.0, true};
  const StiffnessTension slack{0.0, false};
  EXPECT_DOUBLE_EQ(elementTension_N(taut, 1000.0, 0.2, DampingActs::Always), 700.0);
  EXPECT_DOUBLE_EQ(elementTension_N(taut, 1000.0, -2.0, DampingActs::Always), 0.0);
  EXPECT_DOUBLE_EQ(elementTension_N(slack, 1000.0, 5.0, DampingActs::Always), 5000.0);
  EXPECT_DOUBLE_EQ(elementTension_N(slack, 1000.0, -5.0, DampingActs::Always), 0.0);
  const ElementLaw wire{TensionLaw::Linear, 0.0, 2.0e5};
  const auto across = [&](DampingActs acts) {  // from strain -1e-12 to +1e-12 at a rate of 0.3/s
    return elementTension_N(stiffnessTension(wire, 1e-12, 0.0), 1000.0, 0.3, acts) -
           elementTension_N(stiffnessTension(wire, -1e-12, 0.0), 1000.0, 0.3, acts);
  };
  EXPECT_NEAR(across(DampingActs::WhileTaut), 300.0, 1e-6);
  EXPECT_NEAR(across(DampingActs::Always), 0.0, 1e-6);
}

}  // namespace
}  // namespace buoysim
