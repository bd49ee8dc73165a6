#include "analysis/rainflow.hpp"

#include <cmath>
#include <cstddef>
#include <string>

#include "analysis/fatigue_input_error.hpp"

namespace buoysim {
namespace {

RainflowCycle cycleBetween(double from, double to, double count) {
  return RainflowCycle{std::abs(to - from), 0.5 * (from + to), count};
}

// ASTM E1049-85 5.4.4, rules 1-6. `points` holds the points read and not yet discarded; its
// first entry is always the starting point S (rule 5 moves S by discarding the point before
// it), so "range Y contains S" is "Y is the stack's first range".
void countThreePoint(std::span<const double> turning, std::vector<RainflowCycle>& cycles) {
  std::vector<double> points;
  points.reserve(turning.size());
  for (double point : turning) {
    points.push_back(point);  // rule 1
    while (points.size() >= 3) {  // rule 2
      const std::size_t n = points.size();
      const double rangeX = std::abs(points[n - 1] - points[n - 2]);
      const double rangeY = std::abs(points[n - 2] - points[n - 3]);
      if (rangeX < rangeY) break;  // rule 3a
      if (n == 3) {
        // Rule 5: Y contains S: a half cycle; discard S, the next point becomes S.
        cycles.push_back(cycleBetween(points[0], points[1], 0.5));
        points.erase(points.begin());
      } else {
        // Rule 4: a full cycle; discard Y's peak and valley.
        cycles.push_back(cycleBetween(points[n - 3], points[n - 2], 1.0));
        points.erase(points.begin() + static_cast<std::ptrdiff_t>(n - 3),
                     points.begin() + static_cast<std::ptrdiff_t>(n - 1));
      }
    }
  }
  // Rule 6: every range not yet counted is a half cycle.
  for (std::size_t i = 1; i < points.size(); ++i) cycles.push_back(cycleBetween(points[i - 1], points[i], 0.5));
}

// The four-point method: of four consecutive points A B C D, the inner range B-C closes a
// cycle when it lies within both its neighbours' ranges (|BC| <= |AB| and |BC| <= |CD|);
// B and C are removed and the test repeats. The residue's ranges are half cycles.
void countFourPoint(std::span<const double> turning, std::vector<RainflowCycle>& cycles) {
  std::vector<double> residue;
  residue.reserve(turning.size());
  for (double point : turning) {
    residue.push_back(point);
    while (residue.size() >= 4) {
      const std::size_t n = residue.size();
      const double a = residue[n - 4], b = residue[n - 3], c = residue[n - 2], d = residue[n - 1];
      const double inner = std::abs(c - b);
      if (inner > std::abs(b - a) || inner > std::abs(d - c)) break;
      cycles.push_back(cycleBetween(b, c, 1.0));
      residue.erase(residue.begin() + static_cast<std::ptrdiff_t>(n - 3),
                    residue.begin() + static_cast<std::ptrdiff_t>(n - 1));
    }
  }
  for (std::size_t i = 1; i < residue.size(); ++i) cycles.push_back(cycleBetween(residue[i - 1], residue[i], 0.5));
}

}  // namespace

std::vector<double> turningPoints(std::span<const double> samples) {
  std::vector<double> points;
  int direction = 0;  // of the last step kept: +1 up, -1 down, 0 none yet
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double value = samples[i];
    if (!std::isfinite(value)) {
      throw FatigueInputError("sample", "rainflow counting: sample " + std::to_string(i) + " is not finite");
    }
    if (points.empty()) {
      points.push_back(value);
      continue;
    }
    if (value == points.back()) continue;  // a plateau or a repeated value
    const int step = value > points.back() ? 1 : -1;
    if (step == direction) {
      points.back() = value;  // still rising (or falling): the turn lies further on
    } else {
      points.push_back(value);
      direction = step;
    }
  }
  return points;
}

std::vector<RainflowCycle> rainflowCycles(std::span<const double> samples, RainflowMethod method) {
  const std::vector<double> turning = turningPoints(samples);
  std::vector<RainflowCycle> cycles;
  switch (method) {
    case RainflowMethod::AstmThreePoint: countThreePoint(turning, cycles); break;
    case RainflowMethod::FourPoint: countFourPoint(turning, cycles); break;
  }
  return cycles;
}

double totalCycleCount(std::span<const RainflowCycle> cycles) {
  double total = 0.0;
  for (const RainflowCycle& cycle : cycles) total += cycle.count;
  return total;
}

}  // namespace buoysim
