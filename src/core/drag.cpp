#include "drag.hpp"

#include <cmath>

#include "loading_functions.hpp"

namespace buoysim {

namespace {

// Sums written out as ((x + y) + z), the order of the 2-D model when y is 0.
double dot(const Vec3& a, const Vec3& b) { return a.x() * b.x() + a.y() * b.y() + a.z() * b.z(); }

}  // namespace

// eq. 15-18 in 3-D: V_t = (V.t) t, V_n = V - V_t; theta is the angle between t and the
// line of V, folded into [0, pi/2]. D_p acts along V_n, D_q along sign(V.t) t. In a vertical
// plane this is the 2-D rule.
Vec3 elementDrag_N(double dragFactor_kg_m2, double length_m, const Vec3& t, const Vec3& v) {
  const double speedSquared = dot(v, v);
  if (speedSquared == 0.0 || dragFactor_kg_m2 == 0.0) return Vec3::Zero();
  const double along = dot(v, t);      // V . t
  const Vec3 normal = v - along * t;   // V's part normal to the element
  const double normalSpeed = std::sqrt(dot(normal, normal));
  const double alongSpeed = std::abs(along);
  const double speed = std::sqrt(speedSquared);
  // Drag per unit length times the stretched length L (eq. 15-18).
  const double scale_N = dragFactor_kg_m2 * speedSquared * length_m;
  Vec3 drag = Vec3::Zero();
  if (normalSpeed > 0.0) {  // D_p towards V's normal part
    const double normal_N = scale_N * normalLoading(alongSpeed / speed, normalSpeed / speed) / normalSpeed;
    drag += normal_N * normal;
  }
  if (alongSpeed > 0.0) {  // D_q along the element, towards V's tangential part
    const double theta = std::atan2(normalSpeed, alongSpeed);
    const double tangential_N = scale_N * tangentialLoading(theta) * (along > 0.0 ? 1.0 : -1.0);
    drag += tangential_N * t;
  }
  return drag;
}

void addElementDrag(const Model& model, const Kinematics& kin, NodeForces& forces) {
  const int n = model.elementCount();
  for (int e = 0; e < n; ++e) {
    const Vec3 halfDrag_N =
        0.5 * elementDrag_N(model.dragFactor_kg_m2[e], kin.length_m[e], kin.tangent[e], kin.relativeVelocity_m_s[e]);
    forces.add(e, halfDrag_N);  // eq. 19-20: half to each node
    forces.add(e + 1, halfDrag_N);
  }
}

void addClumpDrag(const Model& model, const Kinematics& kin, NodeForces& forces) {
  const int n = model.elementCount();
  for (int i = 0; i < n; ++i) {
    const double factor = model.clumpDragFactor_kg_m[i];
    if (factor == 0.0) continue;
    const Vec3 v = kin.waterVelocity_m_s[i] - kin.velocity_m_s[i];
    const double speed = std::sqrt(dot(v, v));
    forces.add(i, factor * speed * v);
  }
}

}  // namespace buoysim
