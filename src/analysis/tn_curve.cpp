#include "analysis/tn_curve.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include <fmt/format.h>

#include "analysis/fatigue_input_error.hpp"

namespace buoysim {
namespace {

struct StandardCurveEntry {
  StandardTnCurve curve;
  std::string_view key;
  const char* name;
  double slope_M;
  double constantK_atZeroMean;
  double log10K_perMeanLoadRatio;
};

// API RP 2SK 3rd ed. (2005), its T-N curves for chain, connecting links and wire rope.
// Chain and links: K itself; wire rope: K = 10^(a - b L_m), stored as 10^a and -b.
const std::array<StandardCurveEntry, 5> kStandardCurves{{
    {StandardTnCurve::StudlinkChain, "studlink_chain", "API RP 2SK common studlink chain", 3.0, 1000.0, 0.0},
    {StandardTnCurve::StudlessChain, "studless_chain", "API RP 2SK common studless chain", 3.0, 316.0, 0.0},
    {StandardTnCurve::BaldtKenterLink, "baldt_kenter_link", "API RP 2SK Baldt and Kenter connecting link", 3.0,
     178.0, 0.0},
    {StandardTnCurve::SixStrandRope, "six_strand_rope", "API RP 2SK six-strand wire rope", 4.09, std::pow(10.0, 3.20), -2.79},
    {StandardTnCurve::SpiralStrandRope, "spiral_strand_rope", "API RP 2SK spiral strand wire rope", 5.05, std::pow(10.0, 3.25), -3.43},
}};

const std::array<std::string_view, 5> kStandardKeys{kStandardCurves[0].key, kStandardCurves[1].key,
                                                    kStandardCurves[2].key, kStandardCurves[3].key,
                                                    kStandardCurves[4].key};

const StandardCurveEntry& entryOf(StandardTnCurve curve) {
  for (const StandardCurveEntry& entry : kStandardCurves) {
    if (entry.curve == curve) return entry;
  }
  throw std::invalid_argument("unknown standard T-N curve");
}

void requireMeanLoadRatio(double meanLoadRatio) {
  if (!std::isfinite(meanLoadRatio) || meanLoadRatio < 0.0) {
    throw FatigueInputError("mean_load_ratio",
                            fmt::format("T-N curve: the mean load over the breaking strength must be finite and "
                                        "at least 0, not {}",
                                        meanLoadRatio));
  }
}

}  // namespace

double TnCurve::constantK(double meanLoadRatio) const {
  requireMeanLoadRatio(meanLoadRatio);
  if (log10K_perMeanLoadRatio == 0.0) return constantK_atZeroMean;
  return constantK_atZeroMean * std::pow(10.0, log10K_perMeanLoadRatio * meanLoadRatio);
}

double TnCurve::cyclesToFailure(double rangeRatio, double meanLoadRatio) const {
  if (!std::isfinite(rangeRatio) || rangeRatio < 0.0) {
    throw FatigueInputError("range_ratio", fmt::format("T-N curve: the tension range over the breaking strength "
                                                       "must be finite and at least 0, not {}",
                                                       rangeRatio));
  }
  const double constant = constantK(meanLoadRatio);
  if (rangeRatio == 0.0) return std::numeric_limits<double>::infinity();
  return constant / std::pow(rangeRatio, slope_M);
}

void validateTnCurve(const TnCurve& curve) {
  if (!std::isfinite(curve.slope_M) || curve.slope_M <= 0.0) {
    throw FatigueInputError("M", fmt::format("T-N curve '{}': the slope M must be positive, not {}", curve.name,
                                             curve.slope_M));
  }
  if (!std::isfinite(curve.constantK_atZeroMean) || curve.constantK_atZeroMean <= 0.0) {
    throw FatigueInputError("K", fmt::format("T-N curve '{}': the constant K must be positive, not {}", curve.name,
                                             curve.constantK_atZeroMean));
  }
  if (!std::isfinite(curve.log10K_perMeanLoadRatio)) {
    throw FatigueInputError("K", fmt::format("T-N curve '{}': the slope of log10 K in the mean load must be finite",
                                             curve.name));
  }
}

TnCurve tnCurve(double slope_M, double constantK, std::string name) {
  TnCurve curve{std::move(name), slope_M, constantK, 0.0};
  validateTnCurve(curve);
  return curve;
}

TnCurve standardTnCurve(StandardTnCurve curve) {
  const StandardCurveEntry& entry = entryOf(curve);
  return TnCurve{entry.name, entry.slope_M, entry.constantK_atZeroMean, entry.log10K_perMeanLoadRatio};
}

std::string_view standardTnCurveKey(StandardTnCurve curve) { return entryOf(curve).key; }

std::optional<StandardTnCurve> findStandardTnCurve(std::string_view key) {
  for (const StandardCurveEntry& entry : kStandardCurves) {
    if (entry.key == key) return entry.curve;
  }
  return std::nullopt;
}

std::span<const std::string_view> standardTnCurveKeys() { return kStandardKeys; }

}  // namespace buoysim
