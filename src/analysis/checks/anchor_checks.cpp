#include "analysis/checks/anchor_checks.hpp"

#include "analysis/checks/worst_run.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace buoysim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void requireRuns(std::span<const AnchorLoadSummary> runs, const char* check) {
  if (runs.empty()) throw std::invalid_argument(fmt::format("{}: no runs", check));
}

}  // namespace

AnchorLoadSummary summariseAnchorLoads(const MooringRecord& record, double submergedWeight_N, double friction,
                                       double upliftTolerance_deg) {
  const std::size_t n = record.time_s.size();
  if (n == 0) throw std::invalid_argument("anchor loads: the record holds no samples");
  if (record.anchorHorizontal_N.size() != n || record.anchorUpward_N.size() != n || record.groundedLength_m.size() != n)
    throw std::invalid_argument("anchor loads: the anchor's series and the times differ in length");
  if (!(submergedWeight_N >= 0.0 && friction >= 0.0 && upliftTolerance_deg >= 0.0 && upliftTolerance_deg < 90.0))
    throw std::invalid_argument(fmt::format("anchor loads: weight {} N, friction {}, tolerance {} deg out of range",
                                            submergedWeight_N, friction, upliftTolerance_deg));
  const double tolerance = std::tan(upliftTolerance_deg * std::numbers::pi / 180.0);
  AnchorLoadSummary summary;
  summary.leastHolding = std::numeric_limits<double>::infinity();
  summary.leastHoldingTime_s = record.time_s.front();
  summary.firstUpliftTime_s = kNaN;
  summary.maxHorizontal_N = -1.0;
  long uplifted = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double horizontal_N = record.anchorHorizontal_N[i];
    const double upward_N = record.anchorUpward_N[i];
    if (horizontal_N > 0.0) {
      const double holding = friction * std::max(submergedWeight_N - upward_N, 0.0) / horizontal_N;
      if (holding < summary.leastHolding) {
        summary.leastHolding = holding;
        summary.leastHoldingTime_s = record.time_s[i];
      }
    }
    if (upward_N > tolerance * horizontal_N && upward_N > 0.0) {
      if (uplifted == 0) summary.firstUpliftTime_s = record.time_s[i];
      ++uplifted;
    }
    if (horizontal_N > summary.maxHorizontal_N) {
      summary.maxHorizontal_N = horizontal_N;
      summary.maxHorizontalTime_s = record.time_s[i];
      summary.groundedAtMaxHorizontal_m = record.groundedLength_m[i];
    }
  }
  summary.upliftShare = static_cast<double>(uplifted) / static_cast<double>(n);
  return summary;
}

CheckResult checkSinkerHolding(std::span<const AnchorLoadSummary> runs, double minimumFactor) {
  requireRuns(runs, "sinker holding");
  const std::size_t worst = worstRun(runs, &AnchorLoadSummary::leastHolding, CriterionSense::AtLeast);
  return {verdictOf(runs[worst].leastHolding, CriterionSense::AtLeast, minimumFactor),
          {static_cast<int>(worst), -1, -1, runs[worst].leastHoldingTime_s}};
}

CheckResult checkAnchorUplift(std::span<const AnchorLoadSummary> runs, double maximumShare) {
  requireRuns(runs, "anchor uplift");
  const std::size_t worst = worstRun(runs, &AnchorLoadSummary::upliftShare, CriterionSense::AtMost);
  if (runs[worst].upliftShare == 0.0)  // never lifted: nowhere to point at
    return {verdictOf(0.0, CriterionSense::AtMost, maximumShare), {}};
  return {verdictOf(runs[worst].upliftShare, CriterionSense::AtMost, maximumShare),
          {static_cast<int>(worst), -1, -1, runs[worst].firstUpliftTime_s}};
}

CheckResult checkChainOnSeabed(std::span<const AnchorLoadSummary> runs, double minimumLength_m) {
  requireRuns(runs, "chain on the seabed");
  const std::size_t worst = worstRun(runs, &AnchorLoadSummary::groundedAtMaxHorizontal_m, CriterionSense::AtLeast);
  return {verdictOf(runs[worst].groundedAtMaxHorizontal_m, CriterionSense::AtLeast, minimumLength_m),
          {static_cast<int>(worst), -1, -1, runs[worst].maxHorizontalTime_s}};
}

}  // namespace buoysim
