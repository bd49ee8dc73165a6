#include "analysis/fatigue_damage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "analysis/fatigue_input_error.hpp"

namespace buoysim {
namespace {

// The hours of a leap year: no condition lasts longer in a year.
constexpr double kMostHoursInAYear = 8784.0;

void requirePositive(double value, const char* quantity, const char* what) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw FatigueInputError(quantity, fmt::format("fatigue: {} must be positive, not {}", what, value));
  }
}

void requireNonNegative(double value, const char* quantity, const char* what) {
  if (!std::isfinite(value) || value < 0.0) {
    throw FatigueInputError(quantity, fmt::format("fatigue: {} must be finite and at least 0, not {}", what, value));
  }
}

}  // namespace

double minerDamage(std::span<const RainflowCycle> cycles, const TnCurve& curve, double breakingStrength_N,
                   double meanTension_N) {
  validateTnCurve(curve);
  requirePositive(breakingStrength_N, "breaking_strength_N", "the breaking strength (N)");
  requireNonNegative(meanTension_N, "mean_tension_N", "the mean tension (N)");
  const double constantK = curve.constantK(meanTension_N / breakingStrength_N);
  // n R^M / K rather than n / N: a cycle of zero range adds 0, not n / infinity.
  double sum = 0.0;
  for (const RainflowCycle& cycle : cycles) {
    sum += cycle.count * std::pow(cycle.range / breakingStrength_N, curve.slope_M);
  }
  return sum / constantK;
}

HistoryDamage tensionHistoryDamage(std::span<const double> tension_N, const TnCurve& curve, double breakingStrength_N,
                                   RainflowMethod method) {
  if (tension_N.empty()) throw FatigueInputError("sample", "fatigue: the tension record holds no samples");
  const std::vector<RainflowCycle> cycles = rainflowCycles(tension_N, method);  // checks every sample is finite
  double sum_N = 0.0;
  for (double tension : tension_N) sum_N += tension;
  HistoryDamage result;
  result.meanTension_N = sum_N / static_cast<double>(tension_N.size());
  result.damage = minerDamage(cycles, curve, breakingStrength_N, result.meanTension_N);
  result.cycleCount = totalCycleCount(cycles);
  for (const RainflowCycle& cycle : cycles) result.largestRange_N = std::max(result.largestRange_N, cycle.range);
  return result;
}

double hoursPerYearOf(double probability) {
  if (!std::isfinite(probability) || probability < 0.0 || probability > 1.0) {
    throw FatigueInputError("probability",
                            fmt::format("fatigue: a probability of occurrence must lie in [0, 1], not {}", probability));
  }
  return probability * kHoursPerYear;
}

double annualDamage(const ConditionDamage& condition) {
  requireNonNegative(condition.damage, "damage", "a condition's damage");
  requirePositive(condition.simulatedDuration_s, "duration_s", "the simulated duration (s)");
  requireNonNegative(condition.hoursPerYear, "hours_per_year", "the hours a year");
  if (condition.hoursPerYear > kMostHoursInAYear) {
    throw FatigueInputError("hours_per_year", fmt::format("fatigue: {} hours a year is more than a year holds ({} h)",
                                                          condition.hoursPerYear, kMostHoursInAYear));
  }
  return condition.damage * (3600.0 * condition.hoursPerYear / condition.simulatedDuration_s);
}

FatigueLife fatigueLife(std::span<const ConditionDamage> conditions) {
  FatigueLife result;
  for (const ConditionDamage& condition : conditions) result.annualDamage += annualDamage(condition);
  result.life_years =
      result.annualDamage > 0.0 ? 1.0 / result.annualDamage : std::numeric_limits<double>::infinity();
  return result;
}

}  // namespace buoysim
