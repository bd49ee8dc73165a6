// Dynamics: energy bookkeeping without and with dissipation, buoy heave period.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/line/dynamics.hpp"
#include "core/model/model.hpp"
#include "core/solver/ode.hpp"
#include "core/model/state.hpp"
#include "core/statics/statics.hpp"
#include "test_models.hpp"

namespace buoysim {
namespace {

using L = StateLayout;

// Mechanical energy of a line of linear elements in still water (no waves): kinetic energy,
// potential of the constant nodal net weights, elastic energy 1/2 EA L0 e^2 of stretched
// elements, buoy hydrostatics 1/2 B_Z s^2 and the seabed springs. Written from the physics,
// independently of the force code.
double mechanicalEnergy_J(const Model& model, std::span<const double> y) {
  const int n = model.elementCount();
  const double g = model.ocean.gravity_m_s2();
  auto x = [&](int i) { return i < n ? y[L::kPerNode * i + L::kX] : model.anchor_m.x(); };
  auto z = [&](int i) { return i < n ? y[L::kPerNode * i + L::kZ] : model.anchor_m.z(); };
  double energy = 0.0;
  for (int i = 0; i < n; ++i) {
    const double vx = y[L::kPerNode * i + L::kVX], vz = y[L::kPerNode * i + L::kVZ];
    energy += 0.5 * model.nodeMass_kg[i] * (vx * vx + vz * vz);
    double weight_N = model.clumpNetWeight_N[i];
    if (i > 0) weight_N += 0.5 * model.netWeight_N[i - 1];
    weight_N += 0.5 * model.netWeight_N[i];
    energy -= weight_N * z(i);  // weight acts in +Z
    if (z(i) > model.anchor_m.z()) energy += 0.5 * model.def.seabed.stiffness_N_m * std::pow(z(i) - model.anchor_m.z(), 2);
  }
  energy -= model.buoy.mass_kg * g * z(0);
  const double draft = std::clamp(z(0), 0.0, model.buoy.height_m);
  energy += 0.5 * model.buoy.buoyancyCoeff_N_m * draft * draft;
  for (int e = 0; e < n; ++e) {
    const double strain = (std::hypot(x(e + 1) - x(e), z(e + 1) - z(e)) - model.restLength_m[e]) / model.restLength_m[e];
    if (strain > 0.0) energy += 0.5 * model.axialStiffness_N[e] * model.restLength_m[e] * strain * strain;
  }
  return energy;
}

// A wire line in still water, started from its equilibrium with the buoy lifted and pushed.
struct PluckedLine {
  Model model;
  State start;
  explicit PluckedLine(const ModelDef& def) : model(def), start(solveStatics(model).state) {
    start.y[L::kZ] -= 0.3;   // buoy lifted 0.3 m
    start.y[L::kVX] = 0.5;   // and pushed sideways
  }
};

ModelDef undampedWire() {
  // Shorter than the depth: the wire stays taut and pulls the buoy under its free draft, so
  // the motion has no slack/taut or seabed kinks (an explicit method's order needs smoothness).
  ModelDef def = testing::wireModelDef(20);
  def.line.segments[0].length_m = 49.0;
  def.line.segments[0].axial_stiffness_N = 2.0e5;  // soft, so the line stretches and swings
  def.line.segments[0].drag_normal = 0.0;
  def.buoy.drag_x = 0.0;
  def.buoy.drag_z = 0.0;
  return def;
}

// The equations of motion with the strain memory frozen (the lines here never pass it).
OdeProblem frozenMemoryProblem(Dynamics& dynamics, const std::vector<double>& maxStrain) {
  OdeProblem problem;
  problem.dimension = dynamics.model().stateSize();
  problem.rhs = [&dynamics, &maxStrain](double t, std::span<const double> y, std::span<double> dydt) {
    dynamics.derivatives(t, y, maxStrain, dydt);
  };
  return problem;
}

std::vector<double> energyHistory(const Model& model, const State& start, double duration_s, double rtol) {
  Dynamics dynamics(model, model.ocean);
  const OdeProblem problem = frozenMemoryProblem(dynamics, start.maxStrain);
  IntegratorSettings settings;
  settings.method = IntegratorMethod::Dopri5;
  settings.rtol = rtol;
  settings.atol = rtol;
  auto integrator = makeIntegrator(problem, settings);
  std::vector<double> times;
  for (double t = 0.0; t <= duration_s + 1e-9; t += 0.25) times.push_back(t);
  std::vector<double> energies;
  integrator->integrate(0.0, start.y, times, {}, [&](double, std::span<const double> y) {
    energies.push_back(mechanicalEnergy_J(model, y));
    return true;
  });
  return energies;
}

double largestDrift_J(const std::vector<double>& energies) {
  double drift = 0.0;
  for (double e : energies) drift = std::max(drift, std::abs(e - energies.front()));
  return drift;
}

TEST(Energy, ConservedWithoutDragOrDamping) {
  const PluckedLine line(undampedWire());
  const double input_J = 0.5 * line.model.nodeMass_kg[0] * 0.25;  // the push
  const double tightDrift_J = largestDrift_J(energyHistory(line.model, line.start, 20.0, 1e-12));
  const double looseDrift_J = largestDrift_J(energyHistory(line.model, line.start, 20.0, 1e-9));
  EXPECT_LT(tightDrift_J, 2e-5 * input_J) << "energy drift " << tightDrift_J << " J of " << input_J << " J input";
  // What drift there is belongs to the integration: it shrinks with the tolerance.
  EXPECT_LT(tightDrift_J, 0.1 * looseDrift_J);
}

TEST(Energy, DissipatedByDragAndInternalDamping) {
  ModelDef def = undampedWire();
  def.line.segments[0].damping_Ns = 2000.0;
  def.line.segments[0].drag_normal = 1.2;
  def.buoy.drag_x = 1.2;
  def.buoy.drag_z = 1.2;
  const PluckedLine line(def);
  const std::vector<double> energies = energyHistory(line.model, line.start, 20.0, 1e-10);
  for (size_t k = 1; k < energies.size(); ++k) EXPECT_LT(energies[k], energies[k - 1] + 1e-9) << "sample " << k;
  EXPECT_LT(energies.back(), energies.front() - 0.5 * (energies.front() - energies.back()) - 1e-3);
}

TEST(BuoyHeave, NaturalPeriodIsTwoPiSqrtMassOverBZ) {
  // A light, neutrally buoyant slack line does not disturb the buoy: it heaves freely.
  ModelDef def = testing::wireModelDef(10);
  SegmentDef& line = def.line.segments[0];
  line.mass_per_length_kg_m = 1e-3;
  line.specific_gravity = 1.0;
  line.added_mass = 0.0;
  line.drag_normal = 0.0;
  def.buoy.drag_z = 0.0;
  def.buoy.drag_x = 0.0;
  const Model model(def);
  const double BZ = model.buoy.buoyancyCoeff_N_m;
  const double equilibriumDraft = def.buoy.mass_kg * def.water.gravity_m_s2 / BZ;
  // The line straight below the buoy, compressed to half its length: slack everywhere.
  State start;
  start.y.assign(model.stateSize(), 0.0);
  start.maxStrain.assign(model.elementCount(), 0.0);
  const double top = equilibriumDraft - 0.2;
  for (int i = 0; i < model.freeNodeCount(); ++i) {
    start.y[L::kPerNode * i + L::kZ] = top + (model.anchor_m.z() - top) * model.nodeArc_m[i] / model.nodeArc_m.back();
  }
  Dynamics dynamics(model, model.ocean);
  const OdeProblem problem = frozenMemoryProblem(dynamics, start.maxStrain);
  IntegratorSettings settings;
  settings.rtol = 1e-10;
  settings.atol = 1e-10;
  auto integrator = makeIntegrator(problem, settings);
  std::vector<double> times;
  for (int k = 0; k <= 20000; ++k) times.push_back(k * 1e-3);
  std::vector<double> upCrossings;
  double previous = -0.2;
  integrator->integrate(0.0, start.y, times, {}, [&](double t, std::span<const double> y) {
    const double offset = y[L::kZ] - equilibriumDraft;
    if (previous < 0.0 && offset >= 0.0) upCrossings.push_back(t - 1e-3 * offset / (offset - previous));
    previous = offset;
    return true;
  });
  ASSERT_GE(upCrossings.size(), 3u);
  const double measured = (upCrossings.back() - upCrossings.front()) / static_cast<double>(upCrossings.size() - 1);
  const double mass = def.buoy.mass_kg + 0.5 * line.mass_per_length_kg_m * model.restLength_m[0];
  EXPECT_NEAR(measured, 2.0 * std::numbers::pi * std::sqrt(mass / BZ), 1e-4);
}

}  // namespace
}  // namespace buoysim
