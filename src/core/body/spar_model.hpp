// A spar buoy's built constants (MODEL.md "The buoy as a rigid body"; issue 21): its cylinders
// from the keel up with their areas and Morison coefficients, the faces where the section
// changes (the keel, each step in diameter, the top), and its mass properties. Heights s are
// along the axis above the keel.
#pragma once

#include <vector>

#include "core/body/light_character.hpp"
#include "core/model/model_def.hpp"

namespace buoysim {

struct SparCylinder {
  double base_m = 0.0, top_m = 0.0;
  double diameter_m = 0.0;
  double area_m2 = 0.0;          // pi D^2 / 4
  double dragNormal = 0.0;       // C_dn
  double addedMassNormal = 0.0;  // C_an
  int strips = 1;                // equal strips of at most the spar's strip length
  int firstStrip = 0;            // the hull's strips numbered from the keel up: this cylinder's first
};

// A face normal to the axis: the keel, the annulus where the diameter steps, the top.
struct SparFace {
  double height_m = 0.0;
  double area_m2 = 0.0;      // net of the cylinder beyond it
  double facing = 1.0;       // +1 faces down the axis (pressure pushes it up the axis), -1 up
  double dragAxial = 0.0;    // C_da
  double addedMass_kg = 0.0; // C_aa rho |D^3 - d^3| / 6 along the axis (half a disk's 8/3 rho a^3)
};

struct SparModel {
  std::vector<SparCylinder> cylinders;
  std::vector<SparFace> faces;  // in height order, the keel first
  int stripCount = 0;           // of the whole hull
  double length_m = 0.0;   // of the hull
  double volume_m3 = 0.0;  // of the hull
  double mass_kg = 0.0;
  double centreOfMass_m = 0.0;
  double transverseInertia_kg_m2 = 0.0;  // about the centre of mass, across the axis: m k_t^2
  double axialInertia_kg_m2 = 0.0;       // about the axis: m k_a^2
  double padeye_m = 0.0;
  double superstructureArea_m2 = 0.0, superstructureDrag = 0.0, superstructureCentre_m = 0.0;
  double lightHeight_m = 0.0, lightDivergence_rad = 0.0;
  LightCharacter lightCharacter;  // fixed unless buoy.light.character says otherwise
};

// buoy: a validated spar (validateModelDef); water density for the faces' added mass.
SparModel makeSparModel(const BuoyDef& buoy, double waterDensity_kg_m3);

}  // namespace buoysim
