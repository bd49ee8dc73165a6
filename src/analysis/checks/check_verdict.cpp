#include "analysis/checks/check_verdict.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace buoysim {

CriterionVerdict verdictOf(double value, CriterionSense sense, double limit) {
  if (std::isnan(value) || !std::isfinite(limit))
    throw std::invalid_argument(fmt::format("a check's value {} against a limit {}: expected a number and a finite "
                                            "limit",
                                            value, limit));
  CriterionVerdict verdict{false, value, limit, sense, 0.0};
  const double reserve = sense == CriterionSense::AtLeast ? value - limit : limit - value;
  verdict.pass = reserve >= 0.0;
  verdict.margin = limit == 0.0 ? reserve : reserve / std::abs(limit);
  return verdict;
}

}  // namespace buoysim
