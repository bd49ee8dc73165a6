#include "study/statics_report.hpp"

#include <cmath>
#include <fmt/core.h>

#include "analysis/statistics.hpp"
#include "io/csv_writer.hpp"

namespace buoysim::app {

void writeStaticsProfile(const Model& model, const StaticsResult& statics, const std::filesystem::path& path) {
  CsvWriter csv(path, {{"node", "-"}, {"arc", "m"}, {"x", "m"}, {"y", "m"}, {"z_down", "m"}, {"tension", "N"}, {"strain", "-"}});
  const Frame& frame = statics.frame;
  const int n = model.elementCount();
  for (int i = 0; i <= n; ++i) {
    const int element = i < n ? i : n - 1;
    const double row[] = {static_cast<double>(i), model.nodeArc_m[i], frame.nodeX_m[i], frame.nodeY_m[i], frame.nodeZ_m[i],
                          frame.elementTension_N[element], frame.elementStrain[element]};
    csv.writeRow(row);
  }
  csv.commit();
}

std::string residualText(double residual_N) {
  // A diverged solve leaves NaN or infinity, which a report should say in words.
  return std::isfinite(residual_N) ? fmt::format("{:.2e} N", residual_N) : std::string("not finite");
}

void printStatics(const SceneDef& scene, const Model& model, const StaticsResult& statics) {
  const Frame& frame = statics.frame;
  const CurrentProfile& current = model.ocean.current();
  fmt::print("statics of '{}': {} elements, current {:.3g} m/s towards {:.1f} deg ({} profile), depth {:.4g} m\n",
             scene.name, model.elementCount(), current.surfaceSpeed_m_s(), current.surfaceDirection_deg(),
             toString(current.type()), model.ocean.depth_m());
  fmt::print("  {} after {} iterations, residual {} (tolerance {:.2e} N)\n",
             statics.converged ? "converged" : "NOT CONVERGED", statics.iterations, residualText(statics.residual_N),
             statics.tolerance_N);
  fmt::print("  top tension     {:10.1f} N  {:8.1f} lbf\n", frame.topTension_N(), toPoundsForce(frame.topTension_N()));
  fmt::print("  anchor tension  {:10.1f} N  {:8.1f} lbf\n", frame.anchorTension_N(),
             toPoundsForce(frame.anchorTension_N()));
  const HorizontalOffset offset = horizontalOffset(frame.nodeX_m.front() - model.anchor_m.x(),
                                                   frame.nodeY_m.front() - model.anchor_m.y());
  if (model.prescribedTop()) {
    const auto& f = frame.fairleadForce_N;
    fmt::print("  fairlead at     ({:.2f}, {:.2f}, {:.2f}) m (Z down), load ({:.1f}, {:.1f}, {:.1f}) N\n",
               frame.nodeX_m.front(), frame.nodeY_m.front(), frame.nodeZ_m.front(), f[0], f[1], f[2]);
    return;
  }
  fmt::print("  buoy offset     {:10.2f} m   bearing {:.1f} deg   draft {:.3f} m\n", offset.distance_m,
             offset.bearing_deg, frame.buoyDraft_m);
}

}  // namespace buoysim::app
