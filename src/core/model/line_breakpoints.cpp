#include "core/model/line_breakpoints.hpp"

#include <algorithm>
#include <cmath>

namespace buoysim {

std::vector<double> lineBreakpoints_m(const LineDef& line) {
  std::vector<double> points{0.0};
  double arc_m = 0.0;
  for (const SegmentDef& segment : line.segments) {
    arc_m += segment.length_m;
    points.push_back(arc_m);
  }
  for (const ClumpDef& clump : line.clumps) points.push_back(clump.at_m);
  std::sort(points.begin(), points.end());
  const double tolerance_m = 1e-9 * arc_m;
  points.erase(std::unique(points.begin(), points.end(),
                           [&](double a, double b) { return std::abs(a - b) <= tolerance_m; }),
               points.end());
  return points;
}

}  // namespace buoysim
