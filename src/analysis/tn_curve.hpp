// T-N curves of mooring components (API RP 2SK 3rd ed., 2005, its tension-tension fatigue
// design curves): the number of cycles N to failure at a tension range R,
//
//     N R^M = K,    R = tension range / reference breaking strength,
//
// M the slope, K the constant. For chain the reference breaking strength is, in API RP 2SK,
// that of ORQ chain of the same diameter whatever the grade (OMAE2005-67329, Vargas & Hsu,
// notes that this is conservative for higher grades); the caller passes the strength to use.
// For wire rope K falls with the mean load: log10 K = a - b L_m, L_m the mean tension over the
// reference breaking strength.
//
// The standard curves and their values (StandardTnCurve), as API RP 2SK 3rd ed. gives them:
//   studlink_chain       common studlink chain                M 3.0   K 1000
//   studless_chain       common studless (open link) chain    M 3.0   K 316
//   baldt_kenter_link    Baldt and Kenter connecting links    M 3.0   K 178
//   six_strand_rope      six-strand wire rope (IWRC)          M 4.09  log10 K = 3.20 - 2.79 L_m
//   spiral_strand_rope   spiral strand wire rope              M 5.05  log10 K = 3.25 - 3.43 L_m
// README.md ("Fatigue: rainflow counting, T-N curves, Miner's damage") says which of these could be checked
// against a second source.
// API TR 2FC-2 (2020) advises against the wire-rope curves above tension ranges of 50 % of
// the breaking strength (fretting shortens the life below the curve); this is not applied here.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace buoysim {

struct TnCurve {
  std::string name;                 // for a reviewer: "API RP 2SK common studless chain"
  double slope_M = 3.0;             // M > 0
  double constantK_atZeroMean = 1.0;     // K at L_m = 0 (> 0)
  double log10K_perMeanLoadRatio = 0.0;  // d log10 K / d L_m: 0 for chain, -2.79 / -3.43 for wire rope

  // K at the mean load ratio L_m (mean tension / reference breaking strength, >= 0).
  double constantK(double meanLoadRatio) const;
  // N = K / R^M at the range ratio R (tension range / reference breaking strength, >= 0):
  // +infinity at R = 0.
  double cyclesToFailure(double rangeRatio, double meanLoadRatio) const;
};

// A curve {M, K} given by the user (a K that does not depend on the mean load). Throws
// FatigueInputError naming "M" or "K" when either is not positive and finite.
TnCurve tnCurve(double slope_M, double constantK, std::string name = "T-N curve");
// The same checks of any curve (one assembled field by field), and of a finite slope of K in
// L_m; the fatigue functions call it before they use a curve.
void validateTnCurve(const TnCurve& curve);

enum class StandardTnCurve { StudlinkChain, StudlessChain, BaldtKenterLink, SixStrandRope, SpiralStrandRope };

TnCurve standardTnCurve(StandardTnCurve curve);
// The key a file names it by ("studless_chain", ...), and back: std::nullopt for an unknown
// name (the caller's did-you-mean draws on standardTnCurveKeys()).
std::string_view standardTnCurveKey(StandardTnCurve curve);
std::optional<StandardTnCurve> findStandardTnCurve(std::string_view key);
std::span<const std::string_view> standardTnCurveKeys();

}  // namespace buoysim
