#include "drag.hpp"

#include <cmath>

#include "loading_functions.hpp"

namespace buoysim {

Vec2 elementDrag_N(double dragFactor_kg_m2, double length_m, double tx, double tz, double vx, double vz) {
  const double speedSquared = vx * vx + vz * vz;
  if (speedSquared == 0.0 || dragFactor_kg_m2 == 0.0) return {};
  const double along = vx * tx + vz * tz;  // V . t
  const double normalX = vx - along * tx;  // V's part normal to the element
  const double normalZ = vz - along * tz;
  const double normalSpeed = std::sqrt(normalX * normalX + normalZ * normalZ);
  const double alongSpeed = std::abs(along);
  const double speed = std::sqrt(speedSquared);
  // Drag per unit length times the stretched length L (eq. 15-18).
  const double scale_N = dragFactor_kg_m2 * speedSquared * length_m;
  Vec2 drag;
  if (normalSpeed > 0.0) {  // D_p towards V's normal part
    const double normal_N = scale_N * normalLoading(alongSpeed / speed, normalSpeed / speed) / normalSpeed;
    drag.x += normal_N * normalX;
    drag.z += normal_N * normalZ;
  }
  if (alongSpeed > 0.0) {  // D_q along the element, towards V's tangential part
    const double theta = std::atan2(normalSpeed, alongSpeed);
    const double tangential_N = scale_N * tangentialLoading(theta) * (along > 0.0 ? 1.0 : -1.0);
    drag.x += tangential_N * tx;
    drag.z += tangential_N * tz;
  }
  return drag;
}

void addElementDrag(const Model& model, const Kinematics& kin, NodeForces& forces) {
  const int n = model.elementCount();
  for (int e = 0; e < n; ++e) {
    const Vec2 drag = elementDrag_N(model.dragFactor_kg_m2[e], kin.length_m[e], kin.tx[e], kin.tz[e],
                                    kin.relVx_m_s[e], kin.relVz_m_s[e]);
    forces.add(e, 0.5 * drag.x, 0.5 * drag.z);  // eq. 19-20: half to each node
    forces.add(e + 1, 0.5 * drag.x, 0.5 * drag.z);
  }
}

void addClumpDrag(const Model& model, const Kinematics& kin, NodeForces& forces) {
  const int n = model.elementCount();
  for (int i = 0; i < n; ++i) {
    const double factor = model.clumpDragFactor_kg_m[i];
    if (factor == 0.0) continue;
    const double vx = kin.waterVx_m_s[i] - kin.vx_m_s[i];
    const double vz = kin.waterVz_m_s[i] - kin.vz_m_s[i];
    const double speed = std::sqrt(vx * vx + vz * vz);
    forces.add(i, factor * speed * vx, factor * speed * vz);
  }
}

}  // namespace buoysim
