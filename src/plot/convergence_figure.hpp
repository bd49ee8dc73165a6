// The convergence of a fit (`buoysim fit`): the objective of every evaluation against its
// number, one marker colour per stage of the search, and the best objective so far among
// the evaluations that meet the constraints, as a step line (dashed: the same over a global
// stage's cheaper runs, whose objective is not quite the full one).
#pragma once

#include <string>
#include <vector>

#include "plot/figure_writer.hpp"

namespace buoysim {

struct ConvergencePoint {
  double evaluation = 0.0;  // 1-based number
  double objective = 0.0;
  std::size_t stage = 0;    // index into ConvergenceFigure::stages
  bool feasible = true;     // meets every constraint (and counts for the best so far)
  bool counts = true;       // a full run: of the objective that "best so far" follows
};

struct ConvergenceFigure {
  std::string title;
  std::string objectiveLabel = "Objective (weighted RMS of ln(ours / target))";
  std::vector<std::string> stages;  // e.g. "start", "global (300 s runs)", "local", "sensitivity"
  std::vector<ConvergencePoint> points;
};

// Writes <name>.png/.svg and <name>.csv (evaluation, stage, objective, feasible,
// best_objective: the best so far, empty before the first point that counts).
FigureFiles writeConvergenceFigure(const FigureOutput& output, const ConvergenceFigure& figure);

}  // namespace buoysim
