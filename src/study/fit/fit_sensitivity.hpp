// How well the data pin the fitted parameters down, at the optimum.
//
// J is the Jacobian of the weighted residuals sqrt(w_i) r_i with respect to the parameters
// (in their own units), by central differences of relative step h (one-sided at a bound).
// The covariance of the estimate is the Gauss-Newton one of weighted least squares,
//   C = s^2 (J^T W J)^-1   (here J^T W J = Jw^T Jw with Jw the weighted Jacobian),
// with s^2 = 1 when every target gives its uncertainty (w_i = 1 / sigma_i^2), otherwise
// the residual variance s^2 = sum_i w_i r_i^2 / (m - p) (e.g. Seber & Wild, Nonlinear
// Regression, 2003, ch. 2.1). The inverse is taken on the parameters scaled by their values
// through an eigen-decomposition: directions with an eigenvalue below 1e-10 of the largest
// carry no information, and a parameter with a share of them has no standard error.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "study/fit/fit_evaluator.hpp"
#include "study/fit/fit_file.hpp"

namespace buoysim::study {

struct ParameterSensitivity {
  double value = 0.0;
  std::optional<double> standardError;  // none: not determined (infinite)
  std::string verdict;                  // "well determined", "correlated with X", "not determined by these data"
  std::string explanation;              // the plain-words line
};

struct FitSensitivity {
  std::vector<std::vector<double>> weightedJacobian;  // [target][parameter], per unit of the parameter
  std::vector<ParameterSensitivity> parameters;
  std::vector<std::vector<std::optional<double>>> correlation;  // none where a standard error is none
  bool fromUncertainties = false;  // s^2 = 1; else the residual variance
  double residualScale = 1.0;      // s
  double relativeStep = 0.01;
};

// Evaluates the full cases around best (2 per parameter, from the cache when there).
FitSensitivity computeSensitivity(const FitDef& fit, FitEvaluator& evaluator, const FitEvaluation& best);

// From a Jacobian already taken: the standard errors, correlations and verdicts.
FitSensitivity sensitivityFromJacobian(const FitDef& fit, const std::vector<double>& values,
                                       const std::vector<double>& residuals,
                                       std::vector<std::vector<double>> weightedJacobian);

}  // namespace buoysim::study
