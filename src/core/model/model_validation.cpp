// Validation of the model's defs (the sea's in sea_validation.cpp) and of the run's.
#include "core/model/model_validation.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/body/light_character.hpp"
#include "core/model/line_breakpoints.hpp"
#include "core/model/top_motion.hpp"
#include "core/model/validation_issues.hpp"
#include "core/sea/sea_validation.hpp"

namespace buoysim {

namespace {

// A line needs at least one element per piece; beyond this the run would take days
// and the output gigabytes, so such a number is taken as a typing error.
constexpr int kMaxElements = 2000;
constexpr double kMaxScope = 100.0;  // line length / water depth

// Returns whether depth and gravity are usable by the wave checks.
bool validateWater(const WaterDef& water, IssueList& issues) {
  const bool depthValid = issues.positive(water.depth_m);
  issues.positive(water.density_kg_m3);
  const bool gravityValid = issues.positive(water.gravity_m_s2);
  return depthValid && gravityValid;
}

// A spar (MODEL.md "The buoy as a rigid body"): its cylinders, mass properties and fittings,
// and that it floats.
void validateSpar(const BuoyDef& buoy, const WaterDef& water, IssueList& issues) {
  const bool massValid = issues.positive(buoy.mass_kg);
  if (buoy.cylinders.empty()) {
    issues.add(fieldRef(buoy.cylinders), "expected at least one cylinder (from the keel up), found none");
    return;
  }
  bool shapeValid = true;
  double length_m = 0.0, volume_m3 = 0.0;
  for (const CylinderDef& cylinder : buoy.cylinders) {
    shapeValid = issues.positive(cylinder.length_m) && shapeValid;
    shapeValid = issues.positive(cylinder.diameter_m) && shapeValid;
    for (const double* coefficient : {&cylinder.drag_normal, &cylinder.drag_axial, &cylinder.added_mass_normal,
                                      &cylinder.added_mass_axial})
      issues.nonNegative(*coefficient);
    length_m += cylinder.length_m;
    volume_m3 += std::numbers::pi * cylinder.diameter_m * cylinder.diameter_m / 4.0 * cylinder.length_m;
  }
  const std::string hull = shapeValid ? " (the hull's cylinders are " + number(length_m) + " m long)" : "";
  if (issues.finite(buoy.centre_of_mass_m) && shapeValid &&
      !(buoy.centre_of_mass_m >= 0.0 && buoy.centre_of_mass_m <= length_m))
    issues.add(fieldRef(buoy.centre_of_mass_m),
               "expected a height above the keel within the hull, 0 to " + number(length_m) + " m, found " +
                   number(buoy.centre_of_mass_m),
               {fieldRef(buoy.cylinders)});
  issues.positive(buoy.radius_of_gyration_m);
  issues.positive(buoy.yaw_radius_of_gyration_m);
  issues.finite(buoy.padeye_m);
  issues.positive(buoy.strip_length_m);
  issues.nonNegative(buoy.superstructure.area_m2);
  issues.nonNegative(buoy.superstructure.drag);
  issues.finite(buoy.superstructure.centre_m);
  issues.finite(buoy.light.height_m);
  if (issues.finite(buoy.light.vertical_divergence_deg) &&
      !(buoy.light.vertical_divergence_deg > 0.0 && buoy.light.vertical_divergence_deg < 90.0))
    issues.add(fieldRef(buoy.light.vertical_divergence_deg),
               "expected a half-angle of the beam about the horizontal, 0 < angle < 90 deg, found " +
                   number(buoy.light.vertical_divergence_deg) + hull);
  try {
    LightCharacter::parse(buoy.light.character);
  } catch (const LightCharacterError& error) {
    issues.add(fieldRef(buoy.light.character), error.what());
  }
  if (!(massValid && shapeValid && water.density_kg_m3 > 0.0)) return;
  const double displaced_kg = water.density_kg_m3 * volume_m3;
  if (buoy.mass_kg < displaced_kg) return;
  issues.add(fieldRef(buoy.mass_kg),
             "a spar of " + number(buoy.mass_kg) + " kg sinks: fully submerged its cylinders displace only " +
                 approx(displaced_kg) + " kg of water",
             {fieldRef(buoy.cylinders), fieldRef(water.density_kg_m3)});
}

void validateBuoy(const BuoyDef& buoy, const WaterDef& water, IssueList& issues) {
  if (buoy.model == BuoyModelType::Spar) {
    validateSpar(buoy, water, issues);
    return;
  }
  const double density_kg_m3 = water.density_kg_m3;
  const bool massValid = issues.positive(buoy.mass_kg);
  const bool diameterValid = issues.positive(buoy.diameter_m);
  const bool heightValid = issues.positive(buoy.height_m);
  issues.nonNegative(buoy.drag_x);
  issues.nonNegative(buoy.drag_z);
  issues.nonNegative(buoy.added_mass_kg);
  issues.nonNegative(buoy.mast_height_m);
  if (!(massValid && diameterValid && heightValid && density_kg_m3 > 0.0)) return;
  // The draft is clamped to the cylinder's height (eq. 26): a buoy heavier than the
  // water it displaces fully submerged has no equilibrium at the surface.
  const double displaced_kg =
      density_kg_m3 * std::numbers::pi * buoy.diameter_m * buoy.diameter_m / 4.0 * buoy.height_m;
  if (buoy.mass_kg < displaced_kg) return;
  issues.add(fieldRef(buoy.mass_kg), "a buoy of " + number(buoy.mass_kg) +
                                 " kg sinks: fully submerged it displaces only " +
                                 approx(displaced_kg) + " kg of water (diameter " +
                                 number(buoy.diameter_m) + " m, height " +
                                 number(buoy.height_m) + " m)",
             {fieldRef(buoy.diameter_m), fieldRef(buoy.height_m), fieldRef(water.density_kg_m3)});
}

void validateWind(const WindDef& wind, IssueList& issues) {
  issues.nonNegative(wind.speed_m_s);
  issues.finite(wind.direction_deg);
  issues.positive(wind.reference_height_m);
  if (wind.profile == WindProfileType::Power && issues.finite(wind.power_exponent) &&
      !(wind.power_exponent > 0.0 && wind.power_exponent < 1.0))
    issues.add(fieldRef(wind.power_exponent),
               "expected a power-law exponent 0 < alpha < 1 (0.12 over open sea), found " + number(wind.power_exponent));
  issues.positive(wind.air_density_kg_m3);
}

// The stiffness is given per node or per unit area (exactly one: the field table refuses the
// other key); stiffness_Pa_m = 0 is "not given". The damping keys exclude each other likewise.
void validateSeabed(const SeabedDef& seabed, IssueList& issues) {
  issues.nonNegative(seabed.stiffness_Pa_m);
  issues.positive(seabed.stiffness_N_m);
  issues.nonNegative(seabed.damping_ratio);
  issues.nonNegative(seabed.damping_Pa_s_m);
  issues.nonNegative(seabed.friction);
  issues.positive(seabed.friction_velocity_m_s);
}

void validateAnchor(const ModelDef& def, IssueList& issues) {
  const AnchorDef& anchor = def.anchor;
  if (anchor.type != AnchorType::Sinker) return;
  issues.positive(anchor.mass_kg);
  if (issues.finite(anchor.specific_gravity) && !(anchor.specific_gravity > 1.0))
    issues.add(fieldRef(anchor.specific_gravity),
               "expected a specific gravity > 1 (a sinker heavier than the water), found " +
                   number(anchor.specific_gravity));
  issues.nonNegative(anchor.friction);
  issues.nonNegative(anchor.area_m2);
  issues.nonNegative(anchor.drag);
  if (!issues.nonNegative(anchor.footprint_m2)) return;
  const bool perArea = def.seabed.stiffness_Pa_m != 0.0;
  if (perArea && anchor.footprint_m2 == 0.0)
    issues.add(fieldRef(anchor.footprint_m2),
               "expected the sinker's base area > 0: the seabed's stiffness is per unit area (seabed.stiffness_Pa_m) "
               "and acts on it",
               {fieldRef(def.seabed.stiffness_Pa_m)});
  if (!perArea && anchor.footprint_m2 != 0.0)
    issues.add(fieldRef(anchor.footprint_m2),
               "does not apply: the seabed's stiffness is per node (seabed.stiffness_N_m), and the sinker, one node, "
               "gets that spring; give seabed.stiffness_Pa_m for a contact per unit area",
               {fieldRef(def.seabed.stiffness_N_m)});
}

// Returns whether every length is usable, so that line-wide checks can rely on the sum.
bool validateSegment(const SegmentDef& segment, IssueList& issues) {
  const bool lengthValid = issues.positive(segment.length_m);
  issues.positive(segment.diameter_m);
  issues.positive(segment.mass_per_length_kg_m);
  issues.positive(segment.specific_gravity);
  issues.nonNegative(segment.drag_normal);
  issues.nonNegative(segment.added_mass);
  issues.nonNegative(segment.drag_axial);
  issues.nonNegative(segment.added_mass_normal);
  issues.nonNegative(segment.added_mass_axial);
  issues.nonNegative(segment.damping_Ns);
  if (segment.law == TensionLaw::Synthetic) {
    if (!(std::isfinite(segment.breaking_strength_N) && segment.breaking_strength_N > 0.0))
      issues.add(fieldRef(segment.breaking_strength_N),
                 "a synthetic segment needs a breaking strength > 0, found " +
                     number(segment.breaking_strength_N));
  } else {
    if (!(std::isfinite(segment.axial_stiffness_N) && segment.axial_stiffness_N > 0.0))
      issues.add(fieldRef(segment.axial_stiffness_N),
                 "a chain or wire segment needs an axial stiffness EA > 0, found " +
                     number(segment.axial_stiffness_N));
    issues.positive(segment.breaking_strength_N);  // when given; the unread value passes
  }
  if (segment.proof_load_N) issues.positive(*segment.proof_load_N);
  if (segment.tn_curve && segment.tn_curve->standard.empty()) {  // a named curve is checked by its name
    issues.positive(segment.tn_curve->slope_M);
    issues.positive(segment.tn_curve->constant_K);
  }
  return lengthValid;
}

// Returns whether the clump's position is usable as a node position.
// lengths: the segments' lengths, which the line's length comes from.
bool validateClump(const ClumpDef& clump, double lineLength_m, bool lineLengthKnown,
                   const std::vector<FieldRef>& lengths, IssueList& issues) {
  issues.positive(clump.mass_kg);
  issues.positive(clump.specific_gravity);
  issues.nonNegative(clump.drag);
  issues.nonNegative(clump.area_m2);
  if (!issues.finite(clump.at_m)) return false;
  if (clump.at_m < 0.0) {
    issues.add(fieldRef(clump.at_m), "expected an arc length from the buoy >= 0, found " + number(clump.at_m));
    return false;
  }
  if (lineLengthKnown && clump.at_m >= lineLength_m) {
    issues.add(fieldRef(clump.at_m),
               "the clump at " + number(clump.at_m) + " m is beyond the end of the line, which is " +
                   number(lineLength_m) + " m long; expected 0 <= at_m < " + number(lineLength_m),
               lengths);
    return false;
  }
  return true;
}

// Nodes must fall on every segment joint and clump (MODEL.md), so each piece between
// them needs at least one element.
int piecesOfLine(const LineDef& line) { return static_cast<int>(lineBreakpoints_m(line).size()) - 1; }

void validateLine(const ModelDef& def, IssueList& issues) {
  const LineDef& line = def.line;
  const bool elementsValid = line.elements >= 1 && line.elements <= kMaxElements;
  if (!elementsValid)
    issues.add(fieldRef(line.elements), "expected between 1 and " + std::to_string(kMaxElements) +
                                    " elements, found " + std::to_string(line.elements));
  if (line.segments.empty()) {
    issues.add(fieldRef(line.segments), "expected at least one segment, found none");
    return;
  }
  bool lengthsValid = true;
  double lineLength_m = 0.0;
  std::vector<FieldRef> lengths;
  for (const SegmentDef& segment : line.segments) {
    lengthsValid = validateSegment(segment, issues) && lengthsValid;
    lineLength_m += segment.length_m;
    lengths.push_back(fieldRef(segment.length_m));
  }
  bool clumpsValid = true;
  std::vector<FieldRef> breaks = lengths;  // what places the joints and clumps
  for (const ClumpDef& clump : line.clumps) {
    clumpsValid = validateClump(clump, lineLength_m, lengthsValid, lengths, issues) && clumpsValid;
    breaks.push_back(fieldRef(clump.at_m));
  }
  if (!lengthsValid) return;

  // The buoy's bottom (node 1) can rise no higher than H_b below the surface while the
  // buoy still floats; a shorter line holds it under water. (A prescribed top stretches it.)
  // A spar's padeye, upright and just awash, is its hull's length less the padeye's height down.
  const bool spar = def.buoy.model == BuoyModelType::Spar;
  double submergedPadeye_m = def.buoy.height_m;
  if (spar) {
    submergedPadeye_m = -def.buoy.padeye_m;
    for (const CylinderDef& cylinder : def.buoy.cylinders) submergedPadeye_m += cylinder.length_m;
  }
  const double reach_m = def.water.depth_m - submergedPadeye_m;
  if (def.top.type == TopType::Buoy && std::isfinite(reach_m) && lineLength_m < reach_m) {
    std::vector<FieldRef> reachInputs = lengths;
    reachInputs.insert(reachInputs.end(),
                       {fieldRef(def.water.depth_m), spar ? fieldRef(def.buoy.cylinders) : fieldRef(def.buoy.height_m)});
    const std::string what = spar ? "water.depth_m - (the hull's length - buoy.padeye_m)" : "water.depth_m - buoy.height_m";
    issues.add(fieldRef(line.segments),
               "the line is " + number(lineLength_m) + " m long (unstretched), shorter than " + what + " = " +
                   number(def.water.depth_m) + " - " + number(submergedPadeye_m) + " = " + number(reach_m) +
                   " m: the buoy could not reach the surface",
               reachInputs);
  }
  // A mooring's scope (line length over depth) is rarely above 10; far beyond it the number
  // is a typing error, and element lengths would overflow the arithmetic.
  if (!(lineLength_m <= kMaxScope * def.water.depth_m)) {
    std::vector<FieldRef> scopeInputs = lengths;
    scopeInputs.push_back(fieldRef(def.water.depth_m));
    issues.add(fieldRef(line.segments),
               "the line is " + number(lineLength_m) + " m long (unstretched) in " + number(def.water.depth_m) +
                   " m of water; expected at most " + number(kMaxScope) + " x water.depth_m = " +
                   number(kMaxScope * def.water.depth_m) + " m",
               scopeInputs);
  }
  if (!(clumpsValid && elementsValid)) return;
  const int pieces = piecesOfLine(line);
  if (line.elements < pieces)
    issues.add(fieldRef(line.elements), "segment joints and clumps divide the line into " +
                                    std::to_string(pieces) + " pieces, each needing an " +
                                    "element; expected at least " + std::to_string(pieces) +
                                    " elements, found " + std::to_string(line.elements),
               breaks);
}

// The top block: what a TopMotion needs (and, for airy_particle, a regular wave).
void validateTop(const ModelDef& def, IssueList& issues) {
  const TopDef& top = def.top;
  if (top.type != TopType::Prescribed) return;
  if (!(std::isfinite(top.ramp_s) && top.ramp_s >= 0.0))
    issues.add(fieldRef(top.ramp_s), fmt::format("expected a ramp time >= 0 (0 = none), found {}", top.ramp_s));
  if (top.motion != TopMotionType::Table) {
    issues.finite(top.mean_x_m);
    issues.finite(top.mean_y_m);
    if (issues.finite(top.mean_z_m) && !(top.mean_z_m < def.water.depth_m))
      issues.add(fieldRef(top.mean_z_m),
                 fmt::format("the top's mean depth {} m is at or below the seabed (water.depth_m = {} m); expected "
                             "Z < {}",
                             top.mean_z_m, def.water.depth_m, def.water.depth_m),
                 {fieldRef(def.water.depth_m)});
  }
  if (top.motion == TopMotionType::Sinusoid) {
    for (const AxisSinusoidDef* axis : {&top.x, &top.y, &top.z}) {
      if (!(std::isfinite(axis->amplitude_m) && axis->amplitude_m >= 0.0))
        issues.add(fieldRef(axis->amplitude_m), fmt::format("expected an amplitude >= 0, found {}", axis->amplitude_m));
      if (!(std::isfinite(axis->period_s) && axis->period_s > 0.0))
        issues.add(fieldRef(axis->period_s), fmt::format("expected a period > 0, found {}", axis->period_s));
      issues.finite(axis->phase_deg);
    }
  } else if (top.motion == TopMotionType::AiryParticle) {
    if (def.waves.type != WaveType::Airy)
      issues.add(fieldRef(top.motion),
                 fmt::format("an 'airy_particle' top follows the particle of a regular wave: expected waves.type "
                             "'airy', found '{}'",
                             toString(def.waves.type)),
                 {fieldRef(def.waves.type)});
  } else {
    const TopTableDef& table = top.table;
    const bool withVelocity = !table.velocity_m_s.empty();
    const std::size_t needed = withVelocity ? kMinHermiteRows : kMinAkimaRows;
    // The loader skips this for a file it could not read (it reported that at top.file).
    if (table.time_s.size() < needed || (withVelocity && table.velocity_m_s.size() != table.time_s.size()))
      issues.add(fieldRef(top.file), fmt::format("the motion table has {} rows; expected at least {} ({})",
                                         table.time_s.size(), needed,
                                         withVelocity ? "with velocities" : "without velocities, for the Akima spline"));
  }
}

}  // namespace

std::vector<DefIssue> validateModelDef(const ModelDef& def) {
  IssueList issues([&def](FieldRef member) { return keyPathOfMember(def, member); });
  const bool waterValid = validateWater(def.water, issues);
  validateWaves(def, waterValid, issues);
  issues.finite(def.waves.direction_deg);
  validateCurrent(def, waterValid, issues);
  validateWind(def.wind, issues);
  validateSeabed(def.seabed, issues);
  validateAnchor(def, issues);
  validateBuoy(def.buoy, def.water, issues);
  validateLine(def, issues);
  validateTop(def, issues);
  return issues.take();
}

std::vector<DefIssue> validateSimulationDef(const SimulationDef& def) {
  IssueList issues([&def](FieldRef member) { return keyPathOfMember(def, member); });
  if (issues.positive(def.duration_s)) {
    const std::string duration = number(def.duration_s);
    if (issues.finite(def.output_dt_s) &&
        !(def.output_dt_s > 0.0 && def.output_dt_s <= def.duration_s))
      issues.add(fieldRef(def.output_dt_s),
                 "expected 0 < output_dt_s <= duration_s = " + duration + ", found " +
                     number(def.output_dt_s),
                 {fieldRef(def.duration_s)});
    if (issues.finite(def.analysis_start_s) &&
        !(def.analysis_start_s >= 0.0 && def.analysis_start_s < def.duration_s))
      issues.add(fieldRef(def.analysis_start_s),
                 "expected 0 <= analysis_start_s < duration_s = " + duration + ", found " +
                     number(def.analysis_start_s),
                 {fieldRef(def.duration_s)});
  }
  const IntegratorDef& integrator = def.integrator;
  issues.positive(integrator.rtol);
  issues.positive(integrator.atol);
  const bool fixedStep = integrator.method == IntegratorMethod::GeneralizedAlpha;
  // A fixed-step run's bound is its step; min_step_s bounds the halvings of a hard step.
  const double& upper = fixedStep ? integrator.step_s : integrator.max_step_s;
  const bool maxValid = issues.positive(upper);
  const bool minValid = issues.positive(integrator.min_step_s);
  if (maxValid && minValid && integrator.min_step_s >= upper)
    issues.add(fieldRef(integrator.min_step_s),
               fmt::format("expected min_step_s < {} = {}, found {}", fixedStep ? "step_s" : "max_step_s",
                           number(upper), number(integrator.min_step_s)),
               {fieldRef(upper)});
  if (fixedStep && issues.finite(integrator.rho_infinity) &&
      !(integrator.rho_infinity >= 0.0 && integrator.rho_infinity <= 1.0))
    issues.add(fieldRef(integrator.rho_infinity),
               "expected a spectral radius 0 <= rho_infinity <= 1 (1: no numerical damping), found " +
                   number(integrator.rho_infinity));
  return issues.take();
}

}  // namespace buoysim
