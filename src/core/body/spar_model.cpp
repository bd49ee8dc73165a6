#include "core/body/spar_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace buoysim {

namespace {

double discArea_m2(double diameter_m) { return std::numbers::pi * diameter_m * diameter_m / 4.0; }

// The face between a section of diameter d_below and one of d_above (0 beyond the hull's
// ends), at height s, with the coefficients of the wider section (whose face it is).
SparFace stepFace(double height_m, double belowDiameter_m, double aboveDiameter_m, const CylinderDef& wider,
                  double density_kg_m3) {
  SparFace face;
  face.height_m = height_m;
  face.area_m2 = std::abs(discArea_m2(aboveDiameter_m) - discArea_m2(belowDiameter_m));
  face.facing = aboveDiameter_m > belowDiameter_m ? 1.0 : -1.0;
  face.dragAxial = wider.drag_axial;
  face.addedMass_kg = wider.added_mass_axial * density_kg_m3 *
                      std::abs(std::pow(aboveDiameter_m, 3) - std::pow(belowDiameter_m, 3)) / 6.0;
  return face;
}

}  // namespace

SparModel makeSparModel(const BuoyDef& buoy, double waterDensity_kg_m3) {
  SparModel spar;
  double base_m = 0.0, belowDiameter_m = 0.0;
  const CylinderDef* below = nullptr;
  for (const CylinderDef& def : buoy.cylinders) {
    SparCylinder cylinder;
    cylinder.base_m = base_m;
    cylinder.top_m = base_m + def.length_m;
    cylinder.diameter_m = def.diameter_m;
    cylinder.area_m2 = discArea_m2(def.diameter_m);
    cylinder.dragNormal = def.drag_normal;
    cylinder.addedMassNormal = def.added_mass_normal;
    cylinder.strips = std::max(1, static_cast<int>(std::ceil(def.length_m / buoy.strip_length_m - 1e-9)));
    cylinder.firstStrip = spar.stripCount;
    spar.stripCount += cylinder.strips;
    if (def.diameter_m != belowDiameter_m) {
      const CylinderDef& wider = below == nullptr || def.diameter_m > belowDiameter_m ? def : *below;
      spar.faces.push_back(stepFace(base_m, belowDiameter_m, def.diameter_m, wider, waterDensity_kg_m3));
    }
    spar.volume_m3 += cylinder.area_m2 * def.length_m;
    spar.cylinders.push_back(cylinder);
    base_m = cylinder.top_m;
    belowDiameter_m = def.diameter_m;
    below = &def;
  }
  spar.faces.push_back(stepFace(base_m, belowDiameter_m, 0.0, *below, waterDensity_kg_m3));  // the top
  spar.length_m = base_m;
  spar.mass_kg = buoy.mass_kg;
  spar.centreOfMass_m = buoy.centre_of_mass_m;
  spar.transverseInertia_kg_m2 = buoy.mass_kg * buoy.radius_of_gyration_m * buoy.radius_of_gyration_m;
  spar.axialInertia_kg_m2 = buoy.mass_kg * buoy.yaw_radius_of_gyration_m * buoy.yaw_radius_of_gyration_m;
  spar.padeye_m = buoy.padeye_m;
  spar.superstructureArea_m2 = buoy.superstructure.area_m2;
  spar.superstructureDrag = buoy.superstructure.drag;
  spar.superstructureCentre_m = buoy.superstructure.centre_m;
  spar.lightHeight_m = buoy.light.height_m;
  spar.lightDivergence_rad = buoy.light.vertical_divergence_deg * std::numbers::pi / 180.0;
  spar.lightCharacter = LightCharacter::parse(buoy.light.character);
  return spar;
}

}  // namespace buoysim
