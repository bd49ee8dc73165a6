// The spar as a free rigid body in still water, with no line (MODEL.md "The buoy as a rigid
// body", its checks): the still-water draft, the heave and pitch periods of free decay against
// their closed forms, the waterplane moment's share of GM, and the static heel under a couple.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/body/spar_motion.hpp"
#include "core/solver/ode.hpp"

namespace buoysim {
namespace {

constexpr double kRho = 1025.0, kG = 9.81;

// A single 1.2 m cylinder, 6 m long, ballasted low; no drag, so that free decay does not decay.
BuoyDef fatSpar(double transverseAddedMass) {
  BuoyDef buoy;
  buoy.model = BuoyModelType::Spar;
  buoy.mass_kg = 1500.0;
  CylinderDef hull;
  hull.length_m = 6.0;
  hull.diameter_m = 1.2;
  hull.drag_normal = 0.0;
  hull.drag_axial = 0.0;
  hull.added_mass_normal = transverseAddedMass;
  hull.added_mass_axial = 1.0;
  buoy.cylinders = {hull};
  buoy.centre_of_mass_m = 0.5;
  buoy.radius_of_gyration_m = 1.5;
  buoy.yaw_radius_of_gyration_m = 0.4;
  buoy.padeye_m = 0.0;
  return buoy;
}

Ocean stillWater() {
  WaterDef water;
  water.depth_m = 50.0;
  water.density_kg_m3 = kRho;
  water.gravity_m_s2 = kG;
  WaveDef waves;
  waves.type = WaveType::None;
  CurrentDef current;
  current.speed_m_s = 0.0;
  return Ocean(water, waves, current);
}

// The body alone: y = [roll, pitch, yaw, their rates, padeye (3), its velocity (3)], with an
// optional couple about the horizontal Y axis.
struct FreeSpar {
  explicit FreeSpar(const BuoyDef& def) : spar(makeSparModel(def, kRho)) {}
  SparModel spar;
  Ocean ocean = stillWater();
  Wind wind;
  Vec3 couple_Nm = Vec3::Zero();

  void rhs(double t_s, std::span<const double> y, std::span<double> dydt) const {
    const SparPose pose = sparPose(spar, y.subspan(0, 6), Vec3(y[6], y[7], y[8]), Vec3(y[9], y[10], y[11]));
    SparLoad load = sparLoad(spar, ocean, wind, t_s, pose);
    load.load.tail<3>() += couple_Nm;
    const SparAcceleration a = sparAcceleration(spar, pose, load, Vec3::Zero(), 0.0);
    for (int c = 0; c < 3; ++c) {
      dydt[c] = y[3 + c];
      dydt[3 + c] = a.angles_rad_s2[c];
      dydt[6 + c] = y[9 + c];
      dydt[9 + c] = a.padeye_m_s2[c];
    }
  }
};

double draft_m(const BuoyDef& buoy) { return buoy.mass_kg / (kRho * std::numbers::pi * 0.36); }

// Integrates and returns the times at which component `index` crosses `level` upwards.
std::vector<double> upCrossings(const FreeSpar& body, std::vector<double> y0, int index, double level, double duration_s) {
  OdeProblem problem;
  problem.dimension = 12;
  problem.rhs = [&body](double t, std::span<const double> y, std::span<double> f) { body.rhs(t, y, f); };
  IntegratorSettings settings;
  settings.method = IntegratorMethod::Dopri5;
  settings.rtol = settings.atol = 1e-10;
  auto integrator = makeIntegrator(problem, settings);
  std::vector<double> times;
  for (double t = 0.0; t <= duration_s; t += 0.002) times.push_back(t);
  std::vector<double> crossings;
  double previous = y0[index], previousT = 0.0;
  const double reached_s = integrator->integrate(0.0, y0, times, {}, [&](double t, std::span<const double> y) {
    const double value = y[index];
    if (previous < level && value >= level)
      crossings.push_back(previousT + (t - previousT) * (level - previous) / (value - previous));
    previous = value;
    previousT = t;
    return true;
  });
  EXPECT_NEAR(reached_s, times.back(), 1e-9);
  return crossings;
}

double meanPeriod_s(const std::vector<double>& crossings) {
  EXPECT_GE(crossings.size(), 3u);
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

TEST(SparBody, FloatsUprightAtItsDraftAndStaysThere) {
  FreeSpar body(fatSpar(1.0));
  const double draft = draft_m(fatSpar(1.0));
  const std::vector<double> y0 = {0, 0, 0, 0, 0, 0, 0, 0, draft, 0, 0, 0};
  std::vector<double> dydt(12);
  body.rhs(0.0, y0, dydt);
  for (double value : dydt) EXPECT_NEAR(value, 0.0, 1e-12);
  const SparPose pose = sparPose(body.spar, std::span<const double>(y0).subspan(0, 6), Vec3(0, 0, draft), Vec3::Zero());
  EXPECT_NEAR(sparLoad(body.spar, body.ocean, body.wind, 0.0, pose).waterline_m, draft, 1e-12);
}

// Heave: 2 pi sqrt((m + A33) / (rho g A_wp)), A33 the keel face's rho D^3 / 6.
TEST(SparBody, HeavePeriodMatchesTheClosedForm) {
  const BuoyDef def = fatSpar(1.0);
  FreeSpar body(def);
  const double draft = draft_m(def);
  const double a33 = kRho * std::pow(1.2, 3) / 6.0;
  const double expected_s = 2.0 * std::numbers::pi * std::sqrt((def.mass_kg + a33) / (kRho * kG * std::numbers::pi * 0.36));
  const std::vector<double> crossings = upCrossings(body, {0, 0, 0, 0, 0, 0, 0, 0, draft + 0.01, 0, 0, 0}, 8, draft, 20.0);
  EXPECT_NEAR(meanPeriod_s(crossings) / expected_s, 1.0, 0.02) << "expected " << expected_s << " s";
}

// Pitch without transverse added mass: about the centre of mass (no horizontal force moves it),
// 2 pi sqrt(I / (rho g V GM)), GM = KB + I_wp / V - KG. Without the waterplane moment the
// period would be 21 % longer.
TEST(SparBody, PitchPeriodMatchesTheClosedFormWithTheWaterplaneMoment) {
  const BuoyDef def = fatSpar(0.0);
  FreeSpar body(def);
  const double draft = draft_m(def);
  const double volume = std::numbers::pi * 0.36 * draft;
  const double gm = draft / 2.0 + std::numbers::pi * std::pow(1.2, 4) / 64.0 / volume - def.centre_of_mass_m;
  const double inertia = def.mass_kg * 1.5 * 1.5;
  const double expected_s = 2.0 * std::numbers::pi * std::sqrt(inertia / (kRho * kG * volume * gm));
  const double tilt = 1.0 * std::numbers::pi / 180.0;
  // Tilted by 1 degree about the centre of mass, which stays put: the padeye (keel) swings out.
  const Vec3 axis = -eulerRotation(Vec3(0, tilt, 0)).col(2);
  const Vec3 centre(0, 0, draft - def.centre_of_mass_m);
  const Vec3 keel = centre - def.centre_of_mass_m * axis;
  const std::vector<double> crossings =
      upCrossings(body, {0, tilt, 0, 0, 0, 0, keel.x(), keel.y(), keel.z(), 0, 0, 0}, 1, 0.0, 30.0);
  EXPECT_NEAR(meanPeriod_s(crossings) / expected_s, 1.0, 0.02) << "expected " << expected_s << " s, GM " << gm;
}

// Pitch with the strips' transverse added mass: the coupled surge-pitch of a free body, whose
// effective inertia about the centre of mass is I + A55 - A15^2 / (m + A11).
TEST(SparBody, PitchPeriodWithAddedMassMatchesTheCoupledClosedForm) {
  const BuoyDef def = fatSpar(1.0);
  FreeSpar body(def);
  const double draft = draft_m(def);
  const double area = std::numbers::pi * 0.36, volume = area * draft;
  const double sG = def.centre_of_mass_m;
  const double perMetre = kRho * area;  // C_an = 1
  const double a11 = perMetre * draft;
  const double a15 = perMetre * (draft * draft / 2.0 - sG * draft);  // int (s - s_G) ds over the wet length
  const double a55 = perMetre * (std::pow(draft - sG, 3) + std::pow(sG, 3)) / 3.0;
  const double gm = draft / 2.0 + std::numbers::pi * std::pow(1.2, 4) / 64.0 / volume - sG;
  const double inertia = def.mass_kg * 1.5 * 1.5 + a55 - a15 * a15 / (def.mass_kg + a11);
  const double expected_s = 2.0 * std::numbers::pi * std::sqrt(inertia / (kRho * kG * volume * gm));
  const double tilt = 0.5 * std::numbers::pi / 180.0;
  const Vec3 axis = -eulerRotation(Vec3(0, tilt, 0)).col(2);
  const Vec3 keel = Vec3(0, 0, draft - sG) - sG * axis;
  const std::vector<double> crossings =
      upCrossings(body, {0, tilt, 0, 0, 0, 0, keel.x(), keel.y(), keel.z(), 0, 0, 0}, 1, 0.0, 40.0);
  EXPECT_NEAR(meanPeriod_s(crossings) / expected_s, 1.0, 0.02) << "expected " << expected_s << " s";
}

// The static heel under a couple M about a horizontal axis: the hydrostatic moment at tilt
// theta, with buoyancy equal to the weight, balances it. Small tilts: rho g V GM sin(theta) = M;
// at 20 degrees the wall-sided rho g V sin(theta) (GM + BM tan^2(theta) / 2) = M, exact while the
// waterplane cuts the wall only (here to 0.22 m either side of the axis's waterline).
TEST(SparBody, StaticHeelBalancesTheWallSidedRightingMoment) {
  const BuoyDef def = fatSpar(1.0);
  FreeSpar body(def);
  const double draft = draft_m(def);
  const double volume = std::numbers::pi * 0.36 * draft;
  const double bm = std::numbers::pi * std::pow(1.2, 4) / 64.0 / volume;
  const double gm = draft / 2.0 + bm - def.centre_of_mass_m;
  for (double tiltDeg : {2.0, 20.0}) {
    const double tilt = tiltDeg * std::numbers::pi / 180.0;
    // Heave the tilted spar until its buoyancy carries its weight (the axis's wet length is
    // the upright draft), then read the moment about the centre of mass.
    const Vec3 keel = Vec3(0, 0, draft * std::cos(tilt));
    const std::vector<double> head = {0, tilt, 0, 0, 0, 0};
    const SparPose pose = sparPose(body.spar, head, keel, Vec3::Zero());
    const SparLoad load = sparLoad(body.spar, body.ocean, body.wind, 0.0, pose);
    EXPECT_NEAR(load.load.z(), 0.0, 1e-6 * def.mass_kg * kG);
    const Vec3 centre = pose.offset_m(def.centre_of_mass_m);
    const Vec3 momentAboutCentre = load.load.tail<3>() - centre.cross(load.load.head<3>());
    const double smallAngle = kRho * kG * volume * gm * std::sin(tilt);
    const double wallSided = kRho * kG * volume * std::sin(tilt) * (gm + 0.5 * bm * std::pow(std::tan(tilt), 2));
    // Righting: the moment turns the axis back up (a negative moment about Y for a positive pitch).
    EXPECT_NEAR(-momentAboutCentre.y() / wallSided, 1.0, 1e-9) << tiltDeg << " deg";
    if (tiltDeg < 5.0) {
      EXPECT_NEAR(-momentAboutCentre.y() / smallAngle, 1.0, 0.01) << tiltDeg << " deg";
    }
    EXPECT_NEAR(momentAboutCentre.x(), 0.0, 1e-9 * smallAngle);
  }
}

// The body's energy (J) with no added mass and one cylinder in still water: the rigid body's
// kinetic energy, gravity's -m g Z_G, the strips' buoyancy rho g A int max(Z(s), 0) ds (a wet
// strip's force -rho g A ds is the gradient of rho g A Z ds), and the waterplane moment's
// potential 1/2 rho g I_wp sin(t) tan(t), whose derivative in the tilt t is the moment
// rho g I_wp sin(t) (1 + tan^2(t) / 2).
double bodyEnergy_J(const FreeSpar& body, std::span<const double> y) {
  const SparModel& spar = body.spar;
  const SparPose pose = sparPose(spar, y.subspan(0, 6), Vec3(y[6], y[7], y[8]), Vec3(y[9], y[10], y[11]));
  const SparCylinder& hull = spar.cylinders.front();
  const double keelZ = pose.keel_m().z(), ez = pose.axis.z();
  const double wetEnd = std::clamp(keelZ / -ez, hull.base_m, hull.top_m);
  const double wetIntegral = keelZ * (wetEnd - hull.base_m) + ez * (wetEnd * wetEnd - hull.base_m * hull.base_m) / 2.0;
  const double tilt = pose.tilt_rad();
  const double waterplane_m4 = std::numbers::pi * std::pow(hull.diameter_m, 4) / 64.0;
  return sparKineticEnergy_J(spar, pose) - spar.mass_kg * kG * pose.point_m(spar.centreOfMass_m).z() +
         kRho * kG * hull.area_m2 * wetIntegral + 0.5 * kRho * kG * waterplane_m4 * std::sin(tilt) * std::tan(tilt);
}

// With no drag and no added mass the loads are conservative: over 100 pitch periods of a
// motion in roll, pitch and heave together the energy drifts by less than 1e-3 of the motion's.
TEST(SparBody, EnergyIsConservedWithoutDragOrAddedMass) {
  BuoyDef def = fatSpar(0.0);
  def.cylinders[0].added_mass_axial = 0.0;
  FreeSpar body(def);
  const double draft = draft_m(def);
  const std::vector<double> rest = {0, 0, 0, 0, 0, 0, 0, 0, draft, 0, 0, 0};
  const std::vector<double> y0 = {3.0 * std::numbers::pi / 180.0, 5.0 * std::numbers::pi / 180.0, 0, 0, 0, 0.02,
                                  0, 0, draft + 0.05, 0, 0, 0};
  const double restEnergy = bodyEnergy_J(body, rest);
  const double motionEnergy = bodyEnergy_J(body, y0) - restEnergy;
  ASSERT_GT(motionEnergy, 10.0);
  OdeProblem problem;
  problem.dimension = 12;
  problem.rhs = [&body](double t, std::span<const double> y, std::span<double> f) { body.rhs(t, y, f); };
  IntegratorSettings settings;
  settings.method = IntegratorMethod::Dopri5;
  settings.rtol = settings.atol = 1e-11;
  auto integrator = makeIntegrator(problem, settings);
  const double pitchPeriod_s = 6.47;
  std::vector<double> times;
  for (int k = 0; k <= 100; ++k) times.push_back(k * pitchPeriod_s);
  double worst = 0.0;
  integrator->integrate(0.0, y0, times, {}, [&](double, std::span<const double> y) {
    worst = std::max(worst, std::abs(bodyEnergy_J(body, y) - restEnergy - motionEnergy));
    return true;
  });
  EXPECT_LT(worst, 1e-3 * motionEnergy) << "motion energy " << motionEnergy << " J";
}

}  // namespace
}  // namespace buoysim
