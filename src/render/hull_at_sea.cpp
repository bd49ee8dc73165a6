#include "render/hull_at_sea.hpp"

#include <algorithm>

#include "render/spar_mesh.hpp"
#include "render/system_mesh.hpp"

namespace buoysim {

double followSize_m(const Model& model, const Frame& reference, const SurfaceField& sea) {
  if (!model.hasSpar) return model.buoy.height_m;
  const double waterline_m = std::clamp(sparWaterline_m(sparPlacement(model.spar, reference), sea, reference.time_s),
                                        0.0, model.spar.length_m);
  return std::max(waterline_m, sparHeight_m(model.spar) - waterline_m);
}

Eigen::Vector3f floatTop(const Model& model, const Frame& frame) {
  if (model.hasSpar) return worldPoint(sparPlacement(model.spar, frame).point_m(sparHeight_m(model.spar)));
  return nodePosition(frame, 0) + Eigen::Vector3f(0.0f, static_cast<float>(model.buoy.height_m), 0.0f);
}

HullWaterline hullWaterline(const Model& model, const Frame& frame, const SurfaceField& sea) {
  HullWaterline cut;
  const double rise_m_s = frame.nodeVelocityZ_m_s.empty() ? 0.0 : -frame.nodeVelocityZ_m_s[0];
  if (!model.hasSpar) {
    const double x_m = frame.nodeX_m[0], y_m = frame.nodeY_m.empty() ? 0.0 : frame.nodeY_m[0];
    return {{x_m, y_m, frame.surfaceElevation_m}, 0.5 * model.buoy.diameter_m, rise_m_s};
  }
  const SparPlacement placement = sparPlacement(model.spar, frame);
  const double height_m = sparWaterline_m(placement, sea, frame.time_s);
  const Vec3 at_m = placement.point_m(std::clamp(height_m, 0.0, model.spar.length_m));
  cut.point = {at_m.x(), at_m.y(), sea.elevation_m(at_m.x(), at_m.y(), frame.time_s)};
  cut.hullRise_m_s = rise_m_s;
  if (height_m > 0.0 && height_m < model.spar.length_m) {
    const auto cylinder = std::find_if(model.spar.cylinders.begin(), model.spar.cylinders.end(),
                                       [height_m](const SparCylinder& c) { return height_m < c.top_m; });
    cut.radius_m = 0.5 * cylinder->diameter_m;
  }
  return cut;
}

}  // namespace buoysim
