// Fatigue damage of a mooring component by Miner's rule over its counted tension cycles, and
// its fatigue life over a site's conditions (API RP 2SK 3rd ed., 2005, its fatigue analysis:
// the damage of each sea state from its T-N curve, weighted by the time the sea state lasts in
// a year, summed; the life is the inverse of the annual damage).
//
//   D = sum_i n_i / N_i = sum_i n_i R_i^M / K(L_m)        (Palmgren-Miner)
//       n_i the count of cycle i (1 or 0.5), R_i its range over the reference breaking strength,
//       L_m the record's mean tension over the same strength (wire rope's K depends on it)
//   D_year = sum_c D_c * (3600 h_c / T_c)                  T_c the simulated (analysed) duration
//                                                          of condition c, h_c its hours a year
//   life = 1 / D_year years                                (+infinity when D_year = 0)
#pragma once

#include <span>

#include "analysis/rainflow.hpp"
#include "analysis/tn_curve.hpp"

namespace buoysim {

// A Julian year, 365.25 days: the hours a probability of occurrence of 1 stands for.
inline constexpr double kHoursPerYear = 8766.0;

// Miner's sum of the cycles against the curve. Throws FatigueInputError ("breaking_strength_N")
// for a strength that is not positive and finite, ("mean_tension_N") for a negative or
// non-finite mean, and as validateTnCurve for a bad curve.
double minerDamage(std::span<const RainflowCycle> cycles, const TnCurve& curve, double breakingStrength_N,
                   double meanTension_N);

// One tension record counted and summed: its mean over the samples (equally spaced, as the
// runs' output is), its rainflow cycles, and their damage.
struct HistoryDamage {
  double damage = 0.0;           // D of the record
  double meanTension_N = 0.0;    // the L_m numerator
  double cycleCount = 0.0;       // sum of the counts
  double largestRange_N = 0.0;   // the largest counted range
};
// Throws as turningPoints and minerDamage do, and FatigueInputError ("sample") for an empty record.
HistoryDamage tensionHistoryDamage(std::span<const double> tension_N, const TnCurve& curve, double breakingStrength_N,
                                   RainflowMethod method = RainflowMethod::AstmThreePoint);

// The hours a year a condition of this probability of occurrence lasts (p kHoursPerYear).
// Throws FatigueInputError ("probability") outside [0, 1].
double hoursPerYearOf(double probability);

// A condition's damage over its simulated duration, scaled to its hours in a year.
struct ConditionDamage {
  double damage = 0.0;               // D over the simulated duration
  double simulatedDuration_s = 0.0;  // > 0: the record's analysed length
  double hoursPerYear = 0.0;         // 0 .. 8784 (a leap year)
};
// D (3600 h / T). Throws FatigueInputError ("damage", "duration_s", "hours_per_year").
double annualDamage(const ConditionDamage& condition);

struct FatigueLife {
  double annualDamage = 0.0;  // sum over the conditions
  double life_years = 0.0;    // 1 / annualDamage; +infinity when it is 0
};
FatigueLife fatigueLife(std::span<const ConditionDamage> conditions);

}  // namespace buoysim
