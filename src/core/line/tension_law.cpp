#include "core/line/tension_law.hpp"

#include <algorithm>
#include <cmath>

namespace buoysim::synthetic {

namespace {
// eq. 9 as a polynomial in strain, in units of B_s (Horner form), and its derivative.
double virginPolynomial(double e) {
  return e * (0.6122 + e * (20.0 + e * (-74.730 + e * (185.189 + e * -201.478))));
}
double virginPolynomialSlope(double e) {
  return 0.6122 + e * (2.0 * 20.0 + e * (3.0 * -74.730 + e * (4.0 * 185.189 + e * 5.0 * -201.478)));
}
}  // namespace

double virginTension_N(double strain, double breakingStrength_N) {
  if (strain <= 0.0) return 0.0;
  if (strain <= kFitLimitStrain) return breakingStrength_N * virginPolynomial(strain);
  return breakingStrength_N * (virginPolynomial(kFitLimitStrain) +
                               virginPolynomialSlope(kFitLimitStrain) * (strain - kFitLimitStrain));
}

double virginSlope_N(double strain, double breakingStrength_N) {
  if (strain <= 0.0) return 0.0;
  return breakingStrength_N * virginPolynomialSlope(std::min(strain, kFitLimitStrain));
}

double permanentStrain(double maxStrain, double breakingStrength_N) {
  if (maxStrain <= 0.0) return maxStrain;
  return maxStrain - virginTension_N(maxStrain, breakingStrength_N) / (kElasticSlope * breakingStrength_N);
}

double permanentStrainEq4(double tension_N, double breakingStrength_N) {
  // 29.7 u^2 + 1.194 u - T/B_s = 0 with u = e_p - 0.0107; the positive root.
  const double load = tension_N / breakingStrength_N;
  const double u = (-1.194 + std::sqrt(1.194 * 1.194 + 4.0 * 29.7 * load)) / (2.0 * 29.7);
  return u + 0.0107;
}

}  // namespace buoysim::synthetic

namespace buoysim {

StiffnessTension stiffnessTension(const ElementLaw& element, double strain, double maxStrain) {
  if (element.law == TensionLaw::Linear) {  // eq. 3
    if (strain <= 0.0) return {};
    return {element.axialStiffness_N * strain, true};
  }
  const double breaking_N = element.breakingStrength_N;
  if (strain >= maxStrain) return {synthetic::virginTension_N(strain, breaking_N), strain > 0.0};  // eq. 9
  const double permanent = synthetic::permanentStrain(maxStrain, breaking_N);
  if (strain < permanent) return {};  // slack: below the permanent stretch
  return {synthetic::kElasticSlope * breaking_N * (strain - permanent), true};  // eq. 7-8
}

double stiffnessSlope_N(const ElementLaw& element, double strain, double maxStrain) {
  if (element.law == TensionLaw::Linear) return strain > 0.0 ? element.axialStiffness_N : 0.0;
  const double breaking_N = element.breakingStrength_N;
  if (strain >= maxStrain) return synthetic::virginSlope_N(strain, breaking_N);
  if (strain < synthetic::permanentStrain(maxStrain, breaking_N)) return 0.0;
  return synthetic::kElasticSlope * breaking_N;
}

double firstLoadingStrain(const ElementLaw& element, double tension_N) {
  if (tension_N <= 0.0) return 0.0;
  if (element.law == TensionLaw::Linear) return tension_N / element.axialStiffness_N;
  // Newton on the monotonic virgin curve, from the small-strain slope.
  const double breaking_N = element.breakingStrength_N;
  double strain = tension_N / (0.6122 * breaking_N);
  strain = std::min(strain, 0.05);
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double step = (synthetic::virginTension_N(strain, breaking_N) - tension_N) / synthetic::virginSlope_N(strain, breaking_N);
    strain = std::max(0.5 * strain, strain - step);
    if (std::abs(step) <= 1e-15 * strain) break;
  }
  return strain;
}

}  // namespace buoysim
