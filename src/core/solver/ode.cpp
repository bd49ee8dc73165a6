#include "core/solver/ode.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace buoysim {

void checkIntegrateArguments(const std::string& prefix, int dimension, double t0_s, std::span<const double> y0,
                             std::span<const double> outputTimes_s) {
  if (y0.size() != static_cast<size_t>(dimension))
    throw std::invalid_argument(prefix + "y0 has " + std::to_string(y0.size()) + " entries, the problem " +
                                std::to_string(dimension));
  bool finite = std::isfinite(t0_s);
  for (double value : y0) finite = finite && std::isfinite(value);
  if (!finite) throw std::invalid_argument(prefix + "the initial time and state must be finite");
  for (size_t i = 0; i < outputTimes_s.size(); ++i) {
    const double tOut = outputTimes_s[i];
    if (!std::isfinite(tOut) || tOut < t0_s || (i > 0 && tOut < outputTimes_s[i - 1]))
      throw std::invalid_argument(prefix + "output times must be finite, >= t0 and non-decreasing");
  }
}

std::optional<size_t> reportOutputsAtStart(double t0_s, std::span<const double> y0,
                                           std::span<const double> outputTimes_s, const OutputCallback& onOutput) {
  size_t next = 0;
  while (next < outputTimes_s.size() && outputTimes_s[next] == t0_s) {
    if (onOutput && !onOutput(t0_s, y0)) return std::nullopt;
    ++next;
  }
  return next;
}

}  // namespace buoysim

namespace buoysim {

ErrorMeasure::ErrorMeasure(std::vector<int> groupOf, int dimension, double rtol, double atol)
    : groupOf_(std::move(groupOf)), dimension_(dimension), groupCount_(0), rtol_(rtol), atol_(atol) {
  if (groupOf_.empty()) {
    groupOf_.resize(static_cast<size_t>(dimension));
    for (int m = 0; m < dimension; ++m) groupOf_[m] = m;
  }
  if (groupOf_.size() != static_cast<size_t>(dimension))
    throw std::invalid_argument("error groups: " + std::to_string(groupOf_.size()) + " entries for " +
                                std::to_string(dimension) + " components");
  for (int g : groupOf_) {
    if (g < 0) throw std::invalid_argument("error groups: a negative group number");
    groupCount_ = std::max(groupCount_, g + 1);
  }
  errorSquares_.resize(groupCount_);
  valueSquaresA_.resize(groupCount_);
  valueSquaresB_.resize(groupCount_);
}

double ErrorMeasure::norm(const double* error, const double* a, const double* b) const {
  std::fill(errorSquares_.begin(), errorSquares_.end(), 0.0);
  std::fill(valueSquaresA_.begin(), valueSquaresA_.end(), 0.0);
  std::fill(valueSquaresB_.begin(), valueSquaresB_.end(), 0.0);
  for (int m = 0; m < dimension_; ++m) {
    const int g = groupOf_[m];
    errorSquares_[g] += error[m] * error[m];
    valueSquaresA_[g] += a[m] * a[m];
    valueSquaresB_[g] += b[m] * b[m];
  }
  double sum = 0.0;
  for (int g = 0; g < groupCount_; ++g) {
    const double scale = atol_ + rtol_ * std::sqrt(std::max(valueSquaresA_[g], valueSquaresB_[g]));
    const double r = std::sqrt(errorSquares_[g]) / scale;
    sum += r * r;
  }
  const double result = std::sqrt(sum / groupCount_);
  return std::isfinite(result) ? result : std::numeric_limits<double>::infinity();
}

void ErrorMeasure::weights(const double* y, double* w) const {
  std::fill(valueSquaresA_.begin(), valueSquaresA_.end(), 0.0);
  for (int m = 0; m < dimension_; ++m) valueSquaresA_[groupOf_[m]] += y[m] * y[m];
  for (int g = 0; g < groupCount_; ++g) valueSquaresA_[g] = 1.0 / (atol_ + rtol_ * std::sqrt(valueSquaresA_[g]));
  for (int m = 0; m < dimension_; ++m) w[m] = valueSquaresA_[groupOf_[m]];
}

double ErrorMeasure::weightedNorm(const double* v, const double* w) const {
  // sum_g |e_g|^2 w_g^2 = sum_m (v_m w_m)^2, as the weights are equal within a group.
  double sum = 0.0;
  for (int m = 0; m < dimension_; ++m) {
    const double p = v[m] * w[m];
    sum += p * p;
  }
  return std::sqrt(sum / groupCount_);
}

}  // namespace buoysim
