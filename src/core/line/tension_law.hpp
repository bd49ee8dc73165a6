// Axial tension laws of the line's elements (eq. 3-14).
#pragma once

#include "core/model/model.hpp"
#include "core/model/model_def.hpp"

namespace buoysim {

// Synthetic fibre rope (eq. 4-10). All tensions scale with the breaking strength B_s.
namespace synthetic {

// Slope of the elastic reload line in units of B_s per unit strain (eq. 5, 7).
inline constexpr double kElasticSlope = 7.69;
// The virgin polynomial is used up to this strain (T_v = 0.976 B_s, well past breaking) and
// continued linearly beyond, so that tension stays monotonic in strain.
inline constexpr double kFitLimitStrain = 0.30;

// eq. 9: first-loading tension at a strain above any strain reached before.
double virginTension_N(double strain, double breakingStrength_N);
double virginSlope_N(double strain, double breakingStrength_N);  // dT_v / d(strain)

// The project's permanent strain after loading to maxStrain: where the elastic line through
// (maxStrain, T_v(maxStrain)) with slope 7.69 B_s reaches zero tension (MODEL.md).
double permanentStrain(double maxStrain, double breakingStrength_N);

// The paper's own fit, eq. 4: T = B_s (1.194 (e_p - 0.0107) + 29.7 (e_p - 0.0107)^2),
// solved for e_p at a given tension. Kept to document how it differs from permanentStrain.
double permanentStrainEq4(double tension_N, double breakingStrength_N);

}  // namespace synthetic

// Stiffness tension T_K of one element, and whether it is taut (carries load, so that
// internal damping acts on it). maxStrain is the frozen memory; a strain above it follows
// the virgin curve (the within-step rule of MODEL.md).
struct StiffnessTension {
  double tension_N = 0.0;
  bool taut = false;
};

struct ElementLaw {
  TensionLaw law = TensionLaw::Linear;
  double breakingStrength_N = 0.0;  // Synthetic
  double axialStiffness_N = 0.0;    // Linear: EA
};

// Element e's law, from the model's per-element arrays.
inline ElementLaw elementLaw(const Model& model, int e) {
  return {model.law[e], model.breakingStrength_N[e], model.axialStiffness_N[e]};
}

StiffnessTension stiffnessTension(const ElementLaw& element, double strain, double maxStrain);
// dT_K / d(strain) on the branch stiffnessTension takes (memory frozen): EA (eq. 3), the
// virgin slope (eq. 9), 7.69 B_s on the reload line (eq. 7-8), 0 while slack.
double stiffnessSlope_N(const ElementLaw& element, double strain, double maxStrain);

// The strain at which a first loading reaches tension_N (virgin curve or EA): statics.
double firstLoadingStrain(const ElementLaw& element, double tension_N);

// T = max(0, T_K + T_D), T_D = C_D * strain rate: no compression. DampingActs::WhileTaut (the
// paper's eq. 14): T_D acts only while the element is taut, and a slack one carries nothing.
// DampingActs::Always (as MoorDyn damps): T_D acts at every strain, so a slack element that
// lengthens pulls. The first jumps by C_D * strain rate where an element goes taut; the second
// is continuous there (T_K's slope changes), which an implicit integrator steps through in far
// fewer steps.
inline double elementTension_N(const StiffnessTension& stiffness, double damping_Ns, double strainRate_1_s,
                               DampingActs acts) {
  if (acts == DampingActs::WhileTaut && !stiffness.taut) return 0.0;  // slack: nothing
  const double total_N = stiffness.tension_N + damping_Ns * strainRate_1_s;
  return total_N > 0.0 ? total_N : 0.0;
}

}  // namespace buoysim
