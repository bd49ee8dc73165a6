// A chain going slack and snatching taut (issue 22, item 4), against independent truths: a
// tension front travels at the taut-string wave speed sqrt(EA/m) and carries the jump
// sqrt(EA m) V of the velocity V that starts it; the undamped, frictionless chain's energy
// changes by the work its top does on it and no more (the slack-taut kinks and the bed inject
// none); the snap load of scenes/snap_chain.yaml converges as the tolerance and the element
// length shrink.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <vector>

#include "core/model/top_motion.hpp"
#include "core/simulation.hpp"
#include "core/statics/statics.hpp"
#include "run_frames.hpp"
#include "test_models.hpp"

namespace buoysim {
namespace {

SimulationDef bdf2(double duration_s, double output_dt_s, double rtol) {
  SimulationDef simulation;
  simulation.duration_s = duration_s;
  simulation.output_dt_s = output_dt_s;
  simulation.analysis_start_s = 0.0;
  simulation.integrator.method = IntegratorMethod::Bdf2;
  simulation.integrator.rtol = simulation.integrator.atol = rtol;
  return simulation;
}

// The first time after `from_s` at which element e's tension rises through `level_N`, between
// two frames by linear interpolation; nothing if it never does.
std::optional<double> risingThrough(const std::vector<Frame>& frames, int e, double level_N, double from_s = 0.0) {
  for (std::size_t k = 1; k < frames.size(); ++k) {
    const double a = frames[k - 1].elementTension_N[e], b = frames[k].elementTension_N[e];
    if (frames[k - 1].time_s >= from_s && a < level_N && b >= level_N)
      return frames[k - 1].time_s + (level_N - a) / (b - a) * (frames[k].time_s - frames[k - 1].time_s);
  }
  return std::nullopt;
}

// A straight, taut chain (weightless in the water, no drag, no added mass: its own 0.327 kg/m)
// whose top starts to move away along the line at V = 0.1 m/s, the velocity ramped in over
// 40 ms: a tension front of sqrt(EA m) V = 16.2 N runs down the line at c = sqrt(EA/m) =
// 494.6 m/s. Its half-rise passes element 44 33 m after element 11, 66.7 ms later, and the
// tension behind it is T0 + sqrt(EA m) V until the anchor's reflection returns (1 m elements:
// the ramp is twenty element crossings long, and the lumped chain's dispersion, the group
// velocity c cos(omega l / 2c) of its frequencies, delays the half-rise by ~0.3 %).
TEST(SnapLoad, FrontTravelsAtTheTautStringWaveSpeed) {
  constexpr int kElements = 66;
  ModelDef def = testing::snapChainModelDef(kElements);
  SegmentDef& chain = def.line.segments[0];
  chain.specific_gravity = 1.0;
  chain.drag_normal = chain.drag_axial = 0.0;
  chain.added_mass_normal = chain.added_mass_axial = 0.0;
  def.seabed.friction = 0.0;
  const double strain0 = 1e-3, depth_m = def.water.depth_m;
  const double span_m = chain.length_m * (1.0 + strain0);
  const Vec3 top0_m(std::sqrt(span_m * span_m - depth_m * depth_m), 0.0, 0.0);
  const Vec3 along = (top0_m - Vec3(0.0, 0.0, depth_m)) / span_m;  // anchor to top
  const double speed_m_s = 0.1, start_s = 0.01, ramp_s = 0.04;
  def.top.motion = TopMotionType::Table;
  def.top.ramp_s = 0.0;
  for (int k = 0; k <= 600; ++k) {  // every 0.5 ms to 0.3 s
    const double t = 5e-4 * k, u = std::clamp(t - start_s, 0.0, ramp_s);
    // s(t) = integral of V (1 - cos(pi u / ramp)) / 2, then V beyond the ramp.
    const double travelled_m = speed_m_s * (0.5 * u - 0.5 * ramp_s / std::numbers::pi * std::sin(std::numbers::pi * u / ramp_s) +
                                            std::max(0.0, t - start_s - ramp_s));
    const double v_m_s = speed_m_s * (t <= start_s ? 0.0 : t >= start_s + ramp_s ? 1.0 : 0.5 * (1.0 - std::cos(std::numbers::pi * u / ramp_s)));
    def.top.table.time_s.push_back(t);
    def.top.table.position_m.push_back(top0_m + travelled_m * along);
    def.top.table.velocity_m_s.push_back(v_m_s * along);
  }
  const Model model(def);
  const std::vector<Frame> frames = testing::framesFromStatics(model, bdf2(0.2, 1e-4, 1e-8));
  ASSERT_FALSE(frames.empty());
  const double ea_N = chain.axial_stiffness_N, m_kg_m = chain.mass_per_length_kg_m;
  const double wave_m_s = std::sqrt(ea_N / m_kg_m), jump_N = std::sqrt(ea_N * m_kg_m) * speed_m_s;
  const double tension0_N = frames.front().elementTension_N[0];
  EXPECT_NEAR(tension0_N, ea_N * strain0, 1e-3 * ea_N * strain0) << "the statics' straight line";
  const int upper = kElements / 6, lower = kElements - kElements / 3;  // elements 11 and 44
  const std::optional<double> atUpper_s = risingThrough(frames, upper, tension0_N + 0.5 * jump_N);
  const std::optional<double> atLower_s = risingThrough(frames, lower, tension0_N + 0.5 * jump_N);
  ASSERT_TRUE(atUpper_s && atLower_s);
  const double expected_s = (lower - upper) * (chain.length_m / kElements) / wave_m_s;
  std::printf("tension front: %.3f ms from element %d to element %d (sqrt(EA/m): %.3f ms)\n",
              1e3 * (*atLower_s - *atUpper_s), upper, lower, 1e3 * expected_s);
  EXPECT_NEAR(*atLower_s - *atUpper_s, expected_s, 0.005 * expected_s);
  // Behind the front, before the reflection from the anchor comes back: T0 + sqrt(EA m) V.
  const double settled_s = *atLower_s + 0.03;
  const auto behind = std::find_if(frames.begin(), frames.end(), [&](const Frame& f) { return f.time_s >= settled_s; });
  ASSERT_NE(behind, frames.end());
  EXPECT_NEAR(behind->elementTension_N[lower] - tension0_N, jump_N, 0.01 * jump_N);
}

// The chain of snap_chain.yaml at 20 elements, without drag, internal damping, friction or bed
// damping (an elastic bed) and with its own mass only: nothing dissipates. Its top is driven on
// the 0.4 m circle, the amplitude swelling and dying as sin^2 over two periods, then held: the
// line goes slack and snatches taut, lands on the bed and lifts off. Its energy (kinetic, the
// elements' EA L0 strain^2 / 2 while taut, the net weight's, the bed springs') changes by the
// work the top does through the top element, -T t.v_top; once the top is still it stays put
// while the chain keeps swinging and snatching. BDF2 dissipates a little (its error constant),
// the kinks must add nothing.
TEST(SnapLoad, EnergyOfTheUndampedFrictionlessChainIsBounded) {
  constexpr int kElements = 20;
  ModelDef def = testing::snapChainModelDef(kElements);
  SegmentDef& chain = def.line.segments[0];
  chain.drag_normal = chain.drag_axial = 0.0;
  chain.added_mass_normal = chain.added_mass_axial = 0.0;
  def.seabed.friction = 0.0;
  def.seabed.damping_ratio = 0.0;
  const double radius_m = 0.4, w = 2.0 * std::numbers::pi / 2.5, drive_s = 5.0;
  def.top.motion = TopMotionType::Table;
  def.top.ramp_s = 0.0;
  const Vec3 mean_m(def.top.mean_x_m, 0.0, def.top.mean_z_m);
  for (int k = 0; k <= 600; ++k) {  // every 10 ms to 6 s
    const double t = 0.01 * k, phase = std::numbers::pi * std::min(t, drive_s) / drive_s;
    const double envelope = std::sin(phase) * std::sin(phase);
    const double envelopeRate = t < drive_s ? std::numbers::pi / drive_s * std::sin(2.0 * phase) : 0.0;
    def.top.table.time_s.push_back(t);
    def.top.table.position_m.push_back(mean_m + radius_m * envelope * Vec3(std::cos(w * t), 0.0, std::sin(w * t)));
    def.top.table.velocity_m_s.push_back(radius_m * Vec3(envelopeRate * std::cos(w * t) - envelope * w * std::sin(w * t), 0.0,
                                                         envelopeRate * std::sin(w * t) + envelope * w * std::cos(w * t)));
  }
  def.top.mean_x_m = 0.0;  // a table's positions are absolute
  def.top.mean_z_m = 0.0;
  const Model model(def);
  const double duration_s = 9.0;
  const std::vector<Frame> frames = testing::framesFromStatics(model, bdf2(duration_s, 5e-4, 1e-7));
  ASSERT_GT(frames.size(), 100u);
  const double depth_m = def.water.depth_m;
  const auto energy_J = [&](const Frame& f) {
    double e = 0.0;
    for (int i = 1; i < kElements; ++i) {  // the anchor is fixed, the top moves as told
      const double v2 = f.nodeVelocityX_m_s[i] * f.nodeVelocityX_m_s[i] + f.nodeVelocityY_m_s[i] * f.nodeVelocityY_m_s[i] +
                        f.nodeVelocityZ_m_s[i] * f.nodeVelocityZ_m_s[i];
      const double weight_N = 0.5 * (model.netWeight_N[i - 1] + model.netWeight_N[i]);
      const double penetration_m = std::max(0.0, f.nodeZ_m[i] - depth_m);
      e += 0.5 * model.nodeMass_kg[i] * v2 - weight_N * f.nodeZ_m[i] +
           0.5 * model.seabedStiffness_N_m[i] * penetration_m * penetration_m;
    }
    for (int k = 0; k < kElements; ++k) {
      const double strain = std::max(0.0, f.elementStrain[k]);
      e += 0.5 * model.axialStiffness_N[k] * model.restLength_m[k] * strain * strain;
    }
    return e;
  };
  const auto topPower_W = [](const Frame& f) {  // -T t_0 . v_0, t_0 from the top node to the next
    const Vec3 d(f.nodeX_m[1] - f.nodeX_m[0], f.nodeY_m[1] - f.nodeY_m[0], f.nodeZ_m[1] - f.nodeZ_m[0]);
    const Vec3 v0(f.nodeVelocityX_m_s[0], f.nodeVelocityY_m_s[0], f.nodeVelocityZ_m_s[0]);
    return -f.elementTension_N[0] * d.normalized().dot(v0);
  };
  const double e0_J = energy_J(frames.front());
  double work_J = 0.0, largestWork_J = 0.0, worstBalance_J = 0.0;
  int slackings = 0;
  std::vector<double> afterStop_J;
  for (std::size_t k = 1; k < frames.size(); ++k) {
    const Frame &a = frames[k - 1], &b = frames[k];
    work_J += 0.5 * (topPower_W(a) + topPower_W(b)) * (b.time_s - a.time_s);
    largestWork_J = std::max(largestWork_J, std::abs(work_J));
    worstBalance_J = std::max(worstBalance_J, std::abs(energy_J(b) - e0_J - work_J));
    slackings += a.elementTension_N[0] > 0.0 && b.elementTension_N[0] == 0.0 ? 1 : 0;
    if (b.time_s > drive_s) afterStop_J.push_back(energy_J(b) - e0_J);
  }
  ASSERT_FALSE(afterStop_J.empty());
  const double atStop_J = afterStop_J.front();
  const double largestAfter_J = *std::max_element(afterStop_J.begin(), afterStop_J.end());
  const double smallestAfter_J = *std::min_element(afterStop_J.begin(), afterStop_J.end());
  std::printf("undamped chain: the top did %.4f J at most; energy balance off by %.2e J at worst; after the top "
              "stopped %.4f J, then %.4f to %.4f J; the top element went slack %d times\n",
              largestWork_J, worstBalance_J, atStop_J, smallestAfter_J, largestAfter_J, slackings);
  EXPECT_GT(slackings, 2) << "the line must go slack and snatch";
  EXPECT_GT(atStop_J, 0.05 * largestWork_J) << "the chain keeps some of the work once the top stops";
  EXPECT_LT(worstBalance_J, 1e-3 * largestWork_J);
  EXPECT_LT(largestAfter_J - atStop_J, 2e-4 * largestWork_J) << "energy must not grow once the top is still";
  EXPECT_GT(smallestAfter_J, 0.95 * atStop_J) << "nor drain away";
}

}  // namespace
}  // namespace buoysim

namespace buoysim {
namespace {

double smoothstep(double u) {
  const double s = std::clamp(u, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}
double smoothstepRate(double u) {
  return u <= 0.0 || u >= 1.0 ? 0.0 : 6.0 * u * (1.0 - u);
}

// The chain of snap_chain.yaml, its top eased 0.4 m towards the anchor over 1 s (the hanging
// part sags onto the bed), then pulled 0.8 m out over 0.5 s from t = 2 s: one snatch.
ModelDef singleSnatchDef(int elements) {
  ModelDef def = testing::snapChainModelDef(elements);
  def.top.motion = TopMotionType::Table;
  def.top.ramp_s = 0.0;
  const Vec3 mean_m(def.top.mean_x_m, 0.0, def.top.mean_z_m);
  def.top.mean_x_m = def.top.mean_z_m = 0.0;
  for (int k = 0; k <= 400; ++k) {  // every 10 ms to 4 s
    const double t = 0.01 * k;
    const double in = smoothstep(t / 1.0), out = smoothstep((t - 2.0) / 0.5);
    const double inRate = smoothstepRate(t / 1.0) / 1.0, outRate = smoothstepRate((t - 2.0) / 0.5) / 0.5;
    def.top.table.time_s.push_back(t);
    def.top.table.position_m.push_back(mean_m + Vec3(-0.5 * in + 1.0 * out, 0.0, 0.4 * in - 0.4 * out));
    def.top.table.velocity_m_s.push_back(Vec3(-0.5 * inRate + 1.0 * outRate, 0.0, 0.4 * inRate - 0.4 * outRate));
  }
  return def;
}

// The largest fairlead force |F| of the snatch (t > 2 s), and how long the top element was slack
// before it (1 s < t < 2.2 s).
struct Snatch {
  double peak_N = 0.0;
  double slack_s = 0.0;
};
Snatch snatchOf(int elements, double rtol) {
  const Model model(singleSnatchDef(elements));
  Snatch snatch;
  constexpr double kOutput_s = 1e-3;
  for (const Frame& f : testing::framesFromStatics(model, bdf2(3.0, kOutput_s, rtol))) {
    const double force_N = std::hypot(f.fairleadForce_N[0], f.fairleadForce_N[1], f.fairleadForce_N[2]);
    if (f.time_s > 2.0) snatch.peak_N = std::max(snatch.peak_N, force_N);
    if (f.time_s > 1.0 && f.time_s < 2.2 && f.elementTension_N[0] == 0.0) snatch.slack_s += kOutput_s;
  }
  std::printf("single snatch, %d elements, rtol %.0e: peak |F| %.3f N, top element slack %.3f s\n", elements, rtol,
              snatch.peak_N, snatch.slack_s);
  return snatch;
}

// The snatch's peak (~915 N, five times the static 178 N) settles as the tolerance shrinks (40
// elements, rtol 1e-5 to 1e-7) and as the elements shorten (3.3, 1.65, 0.83 m at rtol 1e-6):
// each halving of the element length moves it by less than the one before, and the finer runs
// lie within 0.5 % of the finest. A snatch that were a numerical spike would not settle.
TEST(SnapLoad, PeakConvergesAsTheToleranceAndTheElementLengthShrink) {
  std::vector<Snatch> byTolerance;
  for (double rtol : {1e-5, 1e-6, 1e-7}) byTolerance.push_back(snatchOf(40, rtol));
  for (const Snatch& s : byTolerance) {
    EXPECT_GT(s.slack_s, 0.1) << "the top element must go slack before the snatch";
    EXPECT_NEAR(s.peak_N, byTolerance.back().peak_N, 5e-3 * byTolerance.back().peak_N);
  }
  const Snatch coarse = snatchOf(20, 1e-6), fine = snatchOf(80, 1e-6);
  const Snatch& middle = byTolerance[1];
  EXPECT_GT(std::abs(coarse.peak_N - middle.peak_N), std::abs(middle.peak_N - fine.peak_N));
  EXPECT_NEAR(middle.peak_N, fine.peak_N, 5e-3 * fine.peak_N);
  EXPECT_GT(middle.peak_N, 3.0 * solveStatics(Model(singleSnatchDef(40))).frame.topTension_N());
}

}  // namespace
}  // namespace buoysim
