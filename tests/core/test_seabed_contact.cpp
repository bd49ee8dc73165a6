// The seabed in the units other tools use and the sinker (issue 25), against independent truth:
// the Coulomb limit mu W of a block pulled along the bed, the energy of a chain dropped onto
// it with and without contact damping, the convergence of a grounded chain's touchdown with
// the mesh under a per-area stiffness (and its absence per node), and a sinker's holding in
// the statics against the hand balance of its node.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "core/line/sinker_contact.hpp"
#include "core/model/model.hpp"
#include "core/model/state.hpp"
#include "core/simulation.hpp"
#include "core/statics/statics.hpp"
#include "test_models.hpp"

namespace buoysim {
namespace {

constexpr double kGravity_m_s2 = 9.81;

// A BDF2 run of the whole duration, statistics from t = 0, tight enough to measure the physics.
SimulationDef tightRun(double duration_s, double outputStep_s, double rtol, double atol) {
  SimulationDef simulation;
  simulation.duration_s = duration_s;
  simulation.output_dt_s = outputStep_s;
  simulation.analysis_start_s = 0.0;
  simulation.integrator.method = IntegratorMethod::Bdf2;
  simulation.integrator.rtol = rtol;
  simulation.integrator.atol = atol;
  return simulation;
}

// A 1 t concrete block (specific gravity 2.4, mu 0.5) on a 10 m bed, pulled along it through
// a light 10 m wire (EA 1e5 N) by a top that moves away at ~7.9 mm/s (a 400 s sinusoid of
// 0.5 m): the pull climbs at ~78 N/s, slowly against the block's 10 rad/s on the bed's spring.
ModelDef pulledSinkerDef() {
  ModelDef def;
  def.water.depth_m = 10.0;
  def.waves.type = WaveType::None;
  def.waves.height_m = 0.0;
  def.current.speed_m_s = 0.0;
  def.seabed.damping_ratio = 0.2;  // the bed's spring per node (1e5 N/m) damped at 20 % of critical
  def.top.type = TopType::Prescribed;
  def.top.motion = TopMotionType::Sinusoid;
  def.top.mean_x_m = 10.0;
  def.top.mean_z_m = 9.99;  // 1 cm above the bed: the pull is horizontal to 0.2 %
  def.top.x = {0.5, 400.0, 0.0};
  def.top.ramp_s = 0.0;
  SegmentDef wire;
  wire.law = TensionLaw::Linear;
  wire.length_m = 10.001;  // just slack at the start
  wire.diameter_m = 0.01;
  wire.mass_per_length_kg_m = 0.1;
  wire.specific_gravity = 7.8;
  wire.axial_stiffness_N = 1.0e5;
  wire.damping_Ns = 0.0;
  wire.drag_normal = 0.0;
  wire.added_mass = 0.0;
  def.line.elements = 1;
  def.line.segments = {wire};
  def.anchor.type = AnchorType::Sinker;
  def.anchor.mass_kg = 1000.0;
  def.anchor.specific_gravity = 2.4;
  def.anchor.friction = 0.5;
  return def;
}

TEST(Sinker, PulledAlongTheBedStartsSlidingAtMuTimesItsSubmergedWeight) {
  const ModelDef def = pulledSinkerDef();
  const Model model(def);
  const StaticsResult statics = solveStatics(model);
  ASSERT_TRUE(statics.converged);
  ASSERT_TRUE(statics.sinker.has_value());
  EXPECT_TRUE(statics.sinker->holds);
  const double submergedWeight_N = (1.0 - 1.0 / 2.4) * 1000.0 * kGravity_m_s2;
  const double limit_N = 0.5 * submergedWeight_N;  // 2861 N

  const SimulationDef simulation = tightRun(50.0, 0.02, 1e-7, 1e-7);
  double onsetPull_N = -1.0, largestHeldPull_N = 0.0, heldOffset_m = 0.0, finalDrag_m = 0.0;
  double finalSinkerX_m = 0.0, finalTopX_m = 0.0;
  const SimulationResult result = simulate(model, simulation, statics.state, outputGrid(simulation), [&](const Frame& f) {
    const double pull_N = f.elementTension_N.back();
    if (f.sinkerDragDistance_m == 0.0) {
      largestHeldPull_N = std::max(largestHeldPull_N, pull_N);
      heldOffset_m = f.nodeX_m.back();
    } else if (onsetPull_N < 0.0) {
      onsetPull_N = pull_N;
    }
    finalDrag_m = f.sinkerDragDistance_m;
    finalSinkerX_m = f.nodeX_m.back();
    finalTopX_m = f.nodeX_m.front();
    return true;
  });
  ASSERT_EQ(result.status, RunStatus::Completed) << result.failure;
  std::printf("mu W %.1f N: held up to %.1f N (elastic offset %.4f m), sliding from %.1f N; dragged %.3f m\n", limit_N,
              largestHeldPull_N, heldOffset_m, onsetPull_N, finalDrag_m);
  ASSERT_GT(onsetPull_N, 0.0) << "the block never slid";
  EXPECT_NEAR(onsetPull_N, limit_N, 0.01 * limit_N);
  EXPECT_GT(largestHeldPull_N, 0.99 * limit_N) << "it must hold, without creeping, up to the limit";
  // Held, it stood at the bed's elastic offset pull / K_s (K_s = the per-node 1e5 N/m).
  EXPECT_NEAR(heldOffset_m, largestHeldPull_N / 1.0e5, 2e-3);
  // Sliding, it follows the top (which moved 0.5 sin(2 pi 50 / 400) = 0.354 m) at the wire's
  // stretch mu W / EA L plus the elastic offset mu W / K_s behind it.
  EXPECT_NEAR(finalDrag_m, (finalTopX_m - 10.0) - (limit_N / 1.0e5) - limit_N * 10.001 / 1.0e5 - 0.001, 0.01);
  EXPECT_NEAR(finalSinkerX_m - finalDrag_m, limit_N / 1.0e5, 2e-3);
}

// A chain on a 6 m fresh-water bed (the model basin of scenes/snap_chain.yaml): 20 m of 0.327
// kg/m studless chain, 40 elements, Morison coefficients zero and no internal damping, so
// that only the bed can take energy out. It starts 2 % longer than the straight chord from the
// anchor to an end held 0.1 m above the bed, at rest along the chord, and falls.
ModelDef droppedChainDef(double dampingRatio) {
  ModelDef def;
  def.water = {6.0, 1000.0, kGravity_m_s2};
  def.waves.type = WaveType::None;
  def.waves.height_m = 0.0;
  def.current.speed_m_s = 0.0;
  def.seabed.stiffness_Pa_m = 1.0e6;  // 7.3e3 N/m per metre of chain: 0.4 mm under its weight
  def.seabed.damping_ratio = dampingRatio;
  def.top.type = TopType::Prescribed;
  def.top.mean_x_m = 20.0;
  def.top.mean_z_m = 5.9;
  def.top.ramp_s = 0.0;
  SegmentDef chain;
  chain.law = TensionLaw::Linear;
  chain.chain = true;
  chain.length_m = 1.02 * std::hypot(20.0, 0.1);
  chain.diameter_m = 0.00731;
  chain.mass_per_length_kg_m = 0.327;
  chain.specific_gravity = 7.8;
  chain.axial_stiffness_N = 8.0e4;
  chain.damping_Ns = 0.0;
  chain.drag_model = DragModel::Morison;
  chain.drag_normal = 0.0;
  chain.drag_axial = 0.0;
  chain.added_mass_normal = 0.0;
  chain.added_mass_axial = 0.0;
  def.line.elements = 40;
  def.line.segments = {chain};
  return def;
}

// Kinetic, gravitational (Z down), bed-spring and strain energy of a frame.
double energyOf(const Model& model, const Frame& f) {
  double energy_J = 0.0;
  const int n = model.elementCount();
  for (int i = 1; i < n; ++i) {  // the free nodes between the held end and the anchor
    const double speed2 = std::pow(f.nodeVelocityX_m_s[i], 2) + std::pow(f.nodeVelocityY_m_s[i], 2) +
                          std::pow(f.nodeVelocityZ_m_s[i], 2);
    energy_J += 0.5 * model.nodeMass_kg[i] * speed2;
    const double weight_N = 0.5 * (model.netWeight_N[i - 1] + model.netWeight_N[i]);
    energy_J -= weight_N * f.nodeZ_m[i];
    const double penetration_m = f.nodeZ_m[i] - model.anchor_m.z();
    if (penetration_m > 0.0) energy_J += 0.5 * model.seabedStiffness_N_m[i] * penetration_m * penetration_m;
  }
  for (int e = 0; e < n; ++e)
    if (f.elementStrain[e] > 0.0)
      energy_J += 0.5 * model.axialStiffness_N[e] * f.elementStrain[e] * f.elementStrain[e] * model.restLength_m[e];
  return energy_J;
}

struct DropOutcome {
  double peakKinetic_J = 0.0;
  double lateKinetic_J = 0.0;  // largest over the last 2 s
  double peakVertical_J = 0.0;  // the kinetic energy of the vertical motion, which rings on the bed
  double lateVertical_J = 0.0;
  double startEnergy_J = 0.0;
  double largestEnergyChange_J = 0.0;
  double endEnergy_J = 0.0;
  double restEnergy_J = 0.0;  // the chain at rest on the bed (its statics)
};

DropOutcome dropChain(double dampingRatio) {
  const Model model(droppedChainDef(dampingRatio));
  State start;
  start.y.assign(model.stateSize(), 0.0);
  start.maxStrain.assign(model.elementCount(), 0.0);
  const Vec3 top_m(20.0, 0.0, 5.9);
  for (int i = 1; i < model.freeNodeCount(); ++i)
    StateLayout::setPosition(start.y, i, top_m + (model.anchor_m - top_m) * (model.nodeArc_m[i] / model.nodeArc_m.back()));
  StateLayout::setPosition(start.y, 0, top_m);
  const StaticsResult rest = solveStatics(model);
  EXPECT_TRUE(rest.converged);
  DropOutcome outcome;
  outcome.restEnergy_J = energyOf(model, rest.frame);
  const SimulationDef simulation = tightRun(10.0, 0.005, 1e-7, 1e-8);
  const SimulationResult result = simulate(model, simulation, start, outputGrid(simulation), [&](const Frame& f) {
    const double energy_J = energyOf(model, f);
    if (f.time_s == 0.0) outcome.startEnergy_J = energy_J;
    outcome.largestEnergyChange_J = std::max(outcome.largestEnergyChange_J, std::abs(energy_J - outcome.startEnergy_J));
    outcome.endEnergy_J = energy_J;
    double kinetic_J = 0.0;
    for (int i = 1; i < model.elementCount(); ++i)
      kinetic_J += 0.5 * model.nodeMass_kg[i] *
                   (std::pow(f.nodeVelocityX_m_s[i], 2) + std::pow(f.nodeVelocityZ_m_s[i], 2));
    double vertical_J = 0.0;
    for (int i = 1; i < model.elementCount(); ++i) vertical_J += 0.5 * model.nodeMass_kg[i] * std::pow(f.nodeVelocityZ_m_s[i], 2);
    outcome.peakKinetic_J = std::max(outcome.peakKinetic_J, kinetic_J);
    outcome.peakVertical_J = std::max(outcome.peakVertical_J, vertical_J);
    if (f.time_s >= 8.0) {
      outcome.lateKinetic_J = std::max(outcome.lateKinetic_J, kinetic_J);
      outcome.lateVertical_J = std::max(outcome.lateVertical_J, vertical_J);
    }
    return true;
  });
  EXPECT_EQ(result.status, RunStatus::Completed) << result.failure;
  return outcome;
}

TEST(SeabedDamping, ChainDroppedOntoTheBedSettlesWithDampingAndRingsWithout) {
  const DropOutcome undamped = dropChain(0.0);
  const DropOutcome damped = dropChain(1.0);
  const double drop_J = undamped.startEnergy_J - undamped.restEnergy_J;  // what the fall releases
  std::printf("drop releases %.4f J; undamped: peak KE %.4f J, late KE %.4f J, largest energy change %.2e J; "
              "damped: peak KE %.4f J, late KE %.2e J (vertical %.2e of %.4f J), end energy above rest %.2e J\n",
              drop_J, undamped.peakKinetic_J, undamped.lateKinetic_J, undamped.largestEnergyChange_J,
              damped.peakKinetic_J, damped.lateKinetic_J, damped.lateVertical_J, damped.peakVertical_J,
              damped.endEnergy_J - damped.restEnergy_J);
  ASSERT_GT(drop_J, 0.0);
  // Without damping nothing takes the energy out: it is conserved to the integrator's accuracy
  // and the chain keeps bouncing on the bed's spring.
  EXPECT_LT(undamped.largestEnergyChange_J, 0.02 * drop_J);
  EXPECT_GT(undamped.lateVertical_J, 0.1 * undamped.peakVertical_J);
  // With the bed damped at critical, the landing takes it out: the chain stops bouncing. (What
  // little motion is left runs along the bed, where nothing here, no drag and no friction,
  // can take it out.)
  EXPECT_LT(damped.lateVertical_J, 3e-3 * damped.peakVertical_J);
  EXPECT_LT(damped.endEnergy_J - damped.restEnergy_J, 0.02 * drop_J);
}

// The snap chain's statics (66 m, top 0.6 m above the surface 65.1 m from the anchor, 6 m of
// fresh water) on a soft bed that its weight presses 20 cm in: per unit area, or per node with
// the same stiffness at 40 elements.
struct Grounding {
  // Arc length from the top where the chain is pressed in by half its deepest penetration (the
  // first contact itself is tangential, too flat to place between nodes).
  double touchdownArc_m = 0.0;
  double deepestPenetration_m = 0.0;
  double supportedLength_m = 0.0;  // the bed's reaction over the chain's submerged weight per metre
};

Grounding groundedChain(int elements, bool perArea) {
  ModelDef def = droppedChainDef(0.0);
  def.top.mean_x_m = 65.1;
  def.top.mean_z_m = -0.6;
  def.line.segments[0].length_m = 66.0;
  def.line.elements = elements;
  const double weight_N_m = 0.327 * kGravity_m_s2 * (1.0 - 1.0 / 7.8);
  const double perMetre_N_m2 = weight_N_m / 0.2;  // k d: a 20 cm penetration
  if (perArea) {
    def.seabed.stiffness_Pa_m = perMetre_N_m2 / 0.00731;
  } else {
    def.seabed.stiffness_Pa_m = 0.0;
    def.seabed.stiffness_N_m = perMetre_N_m2 * 66.0 / 40.0;
  }
  const Model model(def);
  const StaticsResult statics = solveStatics(model);
  EXPECT_TRUE(statics.converged) << elements << (perArea ? " per area" : " per node");
  const Frame& f = statics.frame;
  Grounding grounding;
  const double depth_m = model.anchor_m.z();
  for (int i = 1; i < model.elementCount(); ++i) {
    const double penetration_m = f.nodeZ_m[i] - depth_m;
    grounding.deepestPenetration_m = std::max(grounding.deepestPenetration_m, penetration_m);
    if (penetration_m > 0.0) grounding.supportedLength_m += model.seabedStiffness_N_m[i] * penetration_m / weight_N_m;
  }
  const double half_m = depth_m + 0.5 * grounding.deepestPenetration_m;
  for (int i = 1; i < model.elementCount() && grounding.touchdownArc_m == 0.0; ++i)
    if (f.nodeZ_m[i] > half_m) {
      const double above = half_m - f.nodeZ_m[i - 1], below = f.nodeZ_m[i] - half_m;
      grounding.touchdownArc_m = model.nodeArc_m[i - 1] + above / (above + below) * model.restLength_m[i - 1];
    }
  return grounding;
}

TEST(SeabedPerArea, GroundedChainConvergesWithTheMeshAndThePerNodeSpringDoesNot) {
  std::vector<Grounding> area, node;
  for (int elements : {40, 80, 160}) {
    area.push_back(groundedChain(elements, true));
    node.push_back(groundedChain(elements, false));
    std::printf("%3d elements: per area touchdown %.4f m, supported %.4f m, penetration %.5f m; per node touchdown "
                "%.4f m, supported %.4f m, penetration %.5f m\n",
                elements, area.back().touchdownArc_m, area.back().supportedLength_m, area.back().deepestPenetration_m,
                node.back().touchdownArc_m, node.back().supportedLength_m, node.back().deepestPenetration_m);
  }
  // Per area: the bed presses the chain in by w / (k d) = 20 cm at every mesh (less a little
  // near the anchor), and the changes of the touchdown and of the length the bed carries shrink
  // as the elements halve.
  for (const Grounding& g : area) EXPECT_NEAR(g.deepestPenetration_m, 0.2, 0.002);
  const auto change = [](const std::vector<Grounding>& g, int i, double Grounding::*field) {
    return std::abs(g[i + 1].*field - g[i].*field);
  };
  for (double Grounding::*field : {&Grounding::touchdownArc_m, &Grounding::supportedLength_m})
    EXPECT_LT(change(area, 1, field), 0.6 * change(area, 0, field));
  // Per node: each halving of the elements doubles the springs per metre, so the bed under
  // the chain is twice as stiff and its penetration halves: the result follows the mesh. The
  // length the bed carries moves twenty times as far as it does per area.
  for (int i = 0; i < 2; ++i)
    EXPECT_GT(change(node, i, &Grounding::supportedLength_m), 20.0 * change(area, i, &Grounding::supportedLength_m));
  EXPECT_NEAR(node[1].deepestPenetration_m / node[0].deepestPenetration_m, 0.5, 0.03);
  EXPECT_NEAR(node[2].deepestPenetration_m / node[1].deepestPenetration_m, 0.5, 0.03);
}

// The pulled block of the first test, held still by its wire at a slope from a top 2 m above
// the bed: the bed must carry the wire's horizontal pull, and can give mu times its normal
// force, the block's submerged weight and half the wire's net weight less the wire's upward
// pull (the sinker node's balance; the wire has no drag). Near, the wire pulls ~1.9 kN against
// ~2.7 kN of friction; 0.5 m further, ~6.8 kN against ~2.2 kN.
TEST(Sinker, StaticsCompareThePullWithTheFrictionTheBedCanGive) {
  for (const double topX_m : {10.0, 10.5}) {
    ModelDef def = pulledSinkerDef();
    def.top.mean_x_m = topX_m;
    def.top.mean_z_m = 8.0;
    const Model model(def);
    const StaticsResult statics = solveStatics(model);
    ASSERT_TRUE(statics.converged) << topX_m;
    ASSERT_TRUE(statics.sinker.has_value());
    const Frame& f = statics.frame;
    const double dx = f.nodeX_m[0] - f.nodeX_m[1], dz = f.nodeZ_m[0] - f.nodeZ_m[1];
    const double length_m = std::hypot(dx, dz);
    const double tension_N = 1.0e5 * (length_m - 10.001) / 10.001;  // EA strain
    const double horizontal_N = tension_N * dx / length_m;
    const double upward_N = -tension_N * dz / length_m;
    const double halfWire_N = 0.5 * 0.1 * 10.001 * kGravity_m_s2 * (1.0 - 1.0 / 7.8);
    const double normal_N = (1.0 - 1.0 / 2.4) * 1000.0 * kGravity_m_s2 + halfWire_N - upward_N;
    std::printf("top at %.1f m: pull %.1f N, bed force %.1f N, capacity %.1f N, %s\n", topX_m, statics.sinker->pull_N,
                statics.sinker->bedForce_N, statics.sinker->capacity_N, statics.sinker->holds ? "holds" : "drags");
    EXPECT_NEAR(statics.sinker->pull_N, horizontal_N, 1e-6 * tension_N);
    EXPECT_NEAR(statics.sinker->bedForce_N, normal_N, 1e-6 * tension_N);
    EXPECT_NEAR(statics.sinker->capacity_N, 0.5 * normal_N, 1e-6 * tension_N);
    EXPECT_EQ(statics.sinker->holds, topX_m < 10.2) << "held near, dragged 0.5 m further";
  }
}

}  // namespace
}  // namespace buoysim
