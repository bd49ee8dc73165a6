#include "study/fit/fit_sensitivity.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "study/fit/fit_objective.hpp"

namespace buoysim::study {

namespace {

constexpr double kEigenCutoff = 1e-10;          // of the largest eigenvalue: no information
constexpr double kUndeterminedShare = 0.01;     // of a parameter's direction in those
constexpr double kNotDeterminedRelative = 1.0;  // relative standard error: a factor e
constexpr double kWellDeterminedRelative = 0.1;
constexpr double kCorrelated = 0.9;

std::string percent(double fraction) { return fmt::format("{:.2g} %", 100.0 * fraction); }

void judge(const FitDef& fit, FitSensitivity& result, const std::vector<double>& columnNorm) {
  const std::size_t n = fit.parameters.size();
  const double largestColumn = *std::max_element(columnNorm.begin(), columnNorm.end());
  for (std::size_t p = 0; p < n; ++p) {
    ParameterSensitivity& parameter = result.parameters[p];
    const std::string& name = fit.parameters[p].keyPath;
    if (columnNorm[p] <= 1e-12 * largestColumn || columnNorm[p] == 0.0) {
      parameter.verdict = "not determined by these data";
      parameter.explanation = fmt::format("{}: not determined by these data: no target changes with it", name);
      continue;
    }
    if (!parameter.standardError) {
      parameter.verdict = "not determined by these data";
      parameter.explanation =
          fmt::format("{}: not determined by these data: the targets change with it only in a combination with "
                      "other parameters that they cannot tell apart", name);
      continue;
    }
    const double relative = *parameter.standardError / std::max(std::abs(parameter.value), 1e-300);
    std::size_t partner = p;
    double strongest = 0.0;
    for (std::size_t q = 0; q < n; ++q) {
      if (q == p || !result.correlation[p][q]) continue;
      if (std::abs(*result.correlation[p][q]) > strongest) {
        strongest = std::abs(*result.correlation[p][q]);
        partner = q;
      }
    }
    if (relative > kNotDeterminedRelative) {
      parameter.verdict = "not determined by these data";
      parameter.explanation = fmt::format("{}: not determined by these data (standard error {} of its value)", name,
                                          percent(relative));
    } else if (strongest >= kCorrelated) {
      parameter.verdict = fmt::format("correlated with {}", fit.parameters[partner].keyPath);
      parameter.explanation =
          fmt::format("{}: correlated with {} (rho = {:+.2f}): the data fix a combination of the two; standard "
                      "error {} of its value", name, fit.parameters[partner].keyPath, *result.correlation[p][partner],
                      percent(relative));
    } else if (relative <= kWellDeterminedRelative) {
      parameter.verdict = "well determined";
      parameter.explanation = fmt::format("{}: well determined (standard error {} of its value)", name, percent(relative));
    } else {
      parameter.verdict = "loosely determined";
      parameter.explanation =
          fmt::format("{}: loosely determined (standard error {} of its value)", name, percent(relative));
    }
  }
}

}  // namespace

FitSensitivity sensitivityFromJacobian(const FitDef& fit, const std::vector<double>& values,
                                       const std::vector<double>& residuals,
                                       std::vector<std::vector<double>> weightedJacobian) {
  const std::size_t n = fit.parameters.size();
  const std::size_t m = weightedJacobian.size();
  const std::vector<const FitTarget*> targets = allTargets(fit);
  FitSensitivity result;
  result.weightedJacobian = std::move(weightedJacobian);
  result.parameters.resize(n);
  result.correlation.assign(n, std::vector<std::optional<double>>(n));
  // The parameters scaled by their values (by their spans at 0), so that the
  // eigenvalue cut-off compares like with like.
  Eigen::VectorXd scale(static_cast<Eigen::Index>(n));
  for (std::size_t p = 0; p < n; ++p) {
    result.parameters[p].value = values[p];
    const double span = fit.parameters[p].upper - fit.parameters[p].lower;
    scale[static_cast<Eigen::Index>(p)] = values[p] != 0.0 ? std::abs(values[p]) : span;
  }
  Eigen::MatrixXd jacobian(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t p = 0; p < n; ++p)
      jacobian(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(p)) =
          result.weightedJacobian[i][p] * scale[static_cast<Eigen::Index>(p)];
  std::vector<double> columnNorm(n);
  for (std::size_t p = 0; p < n; ++p) columnNorm[p] = jacobian.col(static_cast<Eigen::Index>(p)).norm();

  result.fromUncertainties =
      std::all_of(targets.begin(), targets.end(), [](const FitTarget* target) { return target->fromUncertainty; });
  if (!result.fromUncertainties) {
    double weightedSquares = 0.0;
    for (std::size_t i = 0; i < m; ++i) weightedSquares += targets[i]->weight * residuals[i] * residuals[i];
    const double dof = m > n ? static_cast<double>(m - n) : 1.0;
    result.residualScale = std::sqrt(weightedSquares / dof);
  }

  const Eigen::MatrixXd information = jacobian.transpose() * jacobian;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(information);
  const Eigen::VectorXd& lambda = eigen.eigenvalues();
  const double cutoff = kEigenCutoff * std::max(lambda.maxCoeff(), 0.0);
  Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  std::vector<double> uninformedShare(n, 0.0);
  for (Eigen::Index k = 0; k < lambda.size(); ++k) {
    const Eigen::VectorXd v = eigen.eigenvectors().col(k);
    if (lambda[k] > cutoff && lambda[k] > 0.0) {
      covariance += v * v.transpose() / lambda[k];
    } else {
      for (std::size_t p = 0; p < n; ++p) uninformedShare[p] += v[static_cast<Eigen::Index>(p)] * v[static_cast<Eigen::Index>(p)];
    }
  }
  covariance *= result.residualScale * result.residualScale;
  std::vector<bool> determined(n);
  for (std::size_t p = 0; p < n; ++p) {
    const auto i = static_cast<Eigen::Index>(p);
    determined[p] = uninformedShare[p] < kUndeterminedShare && covariance(i, i) > 0.0 && std::isfinite(covariance(i, i));
    if (determined[p]) result.parameters[p].standardError = std::sqrt(covariance(i, i)) * scale[i];
  }
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t q = 0; q < n; ++q) {
      if (!determined[p] || !determined[q]) continue;
      const auto i = static_cast<Eigen::Index>(p), j = static_cast<Eigen::Index>(q);
      result.correlation[p][q] = std::clamp(covariance(i, j) / std::sqrt(covariance(i, i) * covariance(j, j)), -1.0, 1.0);
    }
  judge(fit, result, columnNorm);
  return result;
}

FitSensitivity computeSensitivity(const FitDef& fit, FitEvaluator& evaluator, const FitEvaluation& best) {
  const std::size_t n = fit.parameters.size();
  const std::vector<const FitTarget*> targets = allTargets(fit);
  const std::vector<double> x = best.values;
  const std::vector<double> center = best.score.residuals;
  std::vector<std::vector<double>> jacobian(targets.size(), std::vector<double>(n, 0.0));
  for (std::size_t p = 0; p < n; ++p) {
    const FitParameter& parameter = fit.parameters[p];
    const double step = fit.sensitivityRelativeStep * (x[p] != 0.0 ? std::abs(x[p]) : parameter.upper - parameter.lower);
    double lowValue = std::max(parameter.lower, x[p] - step);
    double highValue = std::min(parameter.upper, x[p] + step);
    std::vector<double> probe = x;
    probe[p] = highValue;
    std::vector<double> high = evaluator.evaluate(probe, FitFidelity::Full, "sensitivity").score.residuals;
    probe[p] = lowValue;
    std::vector<double> low = evaluator.evaluate(probe, FitFidelity::Full, "sensitivity").score.residuals;
    // A side whose runs failed is replaced by the optimum itself (a one-sided difference).
    if (high.size() != targets.size()) {
      high = center;
      highValue = x[p];
    }
    if (low.size() != targets.size()) {
      low = center;
      lowValue = x[p];
    }
    if (highValue == lowValue) continue;  // no difference to take: the column stays 0
    for (std::size_t i = 0; i < targets.size(); ++i)
      jacobian[i][p] = std::sqrt(targets[i]->weight) * (high[i] - low[i]) / (highValue - lowValue);
  }
  FitSensitivity result = sensitivityFromJacobian(fit, x, center, std::move(jacobian));
  result.relativeStep = fit.sensitivityRelativeStep;
  return result;
}

}  // namespace buoysim::study
