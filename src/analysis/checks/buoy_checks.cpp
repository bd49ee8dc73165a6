#include "analysis/checks/buoy_checks.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "analysis/checks/worst_run.hpp"
#include "analysis/watch_circle.hpp"

namespace buoysim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void requireRuns(std::span<const BuoySummary> runs, const char* check) {
  if (runs.empty()) throw std::invalid_argument(fmt::format("{}: no runs", check));
}

}  // namespace

BuoySummary summariseBuoy(const MooringRecord& record) {
  const std::size_t n = record.time_s.size();
  if (n == 0) throw std::invalid_argument("buoy: the record holds no samples");
  const auto matches = [n](const std::vector<double>& series) { return series.empty() || series.size() == n; };
  if (record.buoyX_m.size() != n || record.buoyY_m.size() != n || !matches(record.freeboard_m) ||
      !matches(record.tilt_deg))
    throw std::invalid_argument("buoy: the buoy's series and the times differ in length");
  BuoySummary summary;
  const WatchCircle circle =
      computeWatchCircle(record.time_s, record.buoyX_m, record.buoyY_m, record.anchorX_m, record.anchorY_m);
  summary.maxOffset_m = circle.maxDistance_m;
  summary.maxOffsetTime_s = circle.maxDistanceTime_s;
  summary.leastFreeboard_m = kNaN;
  summary.firstAwashTime_s = kNaN;
  long awash = 0;
  for (std::size_t i = 0; i < record.freeboard_m.size(); ++i) {
    const double freeboard_m = record.freeboard_m[i];
    if (i == 0 || freeboard_m < summary.leastFreeboard_m) {
      summary.leastFreeboard_m = freeboard_m;
      summary.leastFreeboardTime_s = record.time_s[i];
    }
    if (freeboard_m <= 0.0) {
      if (awash == 0) summary.firstAwashTime_s = record.time_s[i];
      ++awash;
    }
  }
  summary.awashShare = static_cast<double>(awash) / static_cast<double>(n);
  summary.maxTilt_deg = kNaN;
  for (std::size_t i = 0; i < record.tilt_deg.size(); ++i) {
    if (i == 0 || record.tilt_deg[i] > summary.maxTilt_deg) {
      summary.maxTilt_deg = record.tilt_deg[i];
      summary.maxTiltTime_s = record.time_s[i];
    }
  }
  return summary;
}

ReserveBuoyancy checkReserveBuoyancy(std::span<const BuoySummary> runs, double minimumFreeboard_m,
                                     double maximumAwashShare) {
  requireRuns(runs, "reserve buoyancy");
  for (std::size_t r = 0; r < runs.size(); ++r)
    if (std::isnan(runs[r].leastFreeboard_m))
      throw std::invalid_argument(fmt::format("reserve buoyancy: run {} has no freeboard samples", r));
  const std::size_t least = worstRun(runs, &BuoySummary::leastFreeboard_m, CriterionSense::AtLeast);
  const std::size_t mostAwash = worstRun(runs, &BuoySummary::awashShare, CriterionSense::AtMost);
  ReserveBuoyancy reserve;
  reserve.freeboard = {verdictOf(runs[least].leastFreeboard_m, CriterionSense::AtLeast, minimumFreeboard_m),
                       {static_cast<int>(least), -1, -1, runs[least].leastFreeboardTime_s}};
  reserve.awash = {verdictOf(runs[mostAwash].awashShare, CriterionSense::AtMost, maximumAwashShare),
                   {static_cast<int>(mostAwash), -1, -1, runs[mostAwash].firstAwashTime_s}};
  // The freeboard is the check's number; the time awash governs only when it alone fails.
  reserve.governing = !reserve.awash.verdict.pass && reserve.freeboard.verdict.pass ? reserve.awash : reserve.freeboard;
  if (runs[mostAwash].awashShare == 0.0) reserve.awash.where = {};  // never awash: nowhere to point at
  return reserve;
}

CheckResult checkWatchCircle(std::span<const BuoySummary> runs, double allowedRadius_m) {
  requireRuns(runs, "watch circle");
  const std::size_t worst = worstRun(runs, &BuoySummary::maxOffset_m, CriterionSense::AtMost);
  return {verdictOf(runs[worst].maxOffset_m, CriterionSense::AtMost, allowedRadius_m),
          {static_cast<int>(worst), -1, -1, runs[worst].maxOffsetTime_s}};
}

CheckResult checkLightTilt(std::span<const BuoySummary> runs, double allowedTilt_deg) {
  requireRuns(runs, "light tilt");
  for (std::size_t r = 0; r < runs.size(); ++r)
    if (std::isnan(runs[r].maxTilt_deg))
      throw std::invalid_argument(fmt::format("light tilt: run {} has no tilt samples", r));
  const std::size_t worst = worstRun(runs, &BuoySummary::maxTilt_deg, CriterionSense::AtMost);
  return {verdictOf(runs[worst].maxTilt_deg, CriterionSense::AtMost, allowedTilt_deg),
          {static_cast<int>(worst), -1, -1, runs[worst].maxTiltTime_s}};
}

}  // namespace buoysim
