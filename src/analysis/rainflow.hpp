// Rainflow counting of a sampled load history (ASTM E1049-85 (2017), "Standard Practices for
// Cycle Counting in Fatigue Analysis", section 5.4.4), for the fatigue damage of a mooring
// line's tension: the tension ranges of each sea state, counted by rainflow, against the
// component's T-N curve (API RP 2SK 3rd ed., 2005, its fatigue analysis in the time domain).
//
// The history is first reduced to its turning points (turningPoints): the peaks and valleys,
// with its first and last samples, so that samples between turning points (a finer output
// step), repeated values and plateaus change nothing. Then each range is counted once as a
// full cycle (count 1) or a half cycle (count 0.5), with its range |a - b| and mean (a + b) / 2
// in the history's own unit (N for a tension).
//
// Two methods, which give the same counts per range and mean (the test
// RainflowMethods.AgreeOnRandomHistories checks it on random histories, with and without equal
// values) and differ in when a half cycle is counted, and where equal ranges meet, whether a
// cycle is one full count or two halves:
//   AstmThreePoint  the standard's own rainflow counting (5.4.4): three points at a time, a
//                   range that contains the history's starting point counted at once as a
//                   half cycle (rule 5), the ranges left at the end as half cycles (rule 6).
//   FourPoint       the four-point method (Amzallag et al., Int. J. Fatigue 16 (1994) 287,
//                   the FVA and HCM guidelines): an inner range no larger than the ranges
//                   either side of it closes a full cycle; whatever is left at the end is the
//                   residue, each of its ranges counted as a half cycle.
// The default is AstmThreePoint: it is the standard's text itself, rule by rule, so that a
// reviewer can follow a count by hand, and the standard's worked example (its Fig. 6) is
// checked against it directly. FourPoint keeps the residue whole to the end, which is what one needs
// to join records before counting their residue; it is here as the independent cross-check.
#pragma once

#include <span>
#include <vector>

namespace buoysim {

struct RainflowCycle {
  double range = 0.0;  // |peak - valley|, in the history's unit
  double mean = 0.0;   // (peak + valley) / 2
  double count = 0.0;  // 1 for a full cycle, 0.5 for a half cycle
};

enum class RainflowMethod { AstmThreePoint, FourPoint };

// The history's turning points: its first sample, every sample where the history turns
// (a peak or a valley; of a plateau at a turn, its first sample), and its last sample, with
// runs of equal values kept once. Consecutive points alternate up and down. A constant
// history gives one point, an empty one none. Throws FatigueInputError ("sample") for a sample
// that is not finite, naming its index.
std::vector<double> turningPoints(std::span<const double> samples);

// The cycles of the history (any sampled history; it is reduced to its turning points first),
// in the order the method counts them. Throws as turningPoints does.
std::vector<RainflowCycle> rainflowCycles(std::span<const double> samples,
                                          RainflowMethod method = RainflowMethod::AstmThreePoint);

// The sum of the counts: the number of cycles the history holds (half cycles as halves).
double totalCycleCount(std::span<const RainflowCycle> cycles);

}  // namespace buoysim
