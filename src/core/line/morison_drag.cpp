#include "core/line/morison_drag.hpp"

#include <cmath>

namespace buoysim {

Vec3 morisonDrag_N(double normalFactor_kg_m2, double axialFactor_kg_m2, double length_m, const Vec3& t,
                   const Vec3& v) {
  const double along_m_s = v.dot(t);
  const Vec3 normal_m_s = v - along_m_s * t;
  return length_m * (normalFactor_kg_m2 * normal_m_s.norm() * normal_m_s +
                     axialFactor_kg_m2 * std::abs(along_m_s) * along_m_s * t);
}

// With s = V.t and V_n = V - s t:
//   d(|V_n| V_n)/dV = G P,  d(|V_n| V_n)/dt = -G (t V^T + s I),  G = |V_n| I + V_n V_n^T / |V_n|,
//   d(|s| s t)/dV = 2 |s| t t^T,  d(|s| s t)/dt = |s| s I + 2 |s| t V^T.
ElementDragDerivatives morisonDragDerivatives(double normalFactor_kg_m2, double axialFactor_kg_m2, double length_m,
                                              const Vec3& t, const Vec3& v) {
  ElementDragDerivatives result;
  const Mat3 identity = Mat3::Identity();
  const double along_m_s = v.dot(t);
  const Vec3 normal_m_s = v - along_m_s * t;
  const double normalSpeed_m_s = normal_m_s.norm();
  const double alongSpeed_m_s = std::abs(along_m_s);
  result.drag_N = morisonDrag_N(normalFactor_kg_m2, axialFactor_kg_m2, length_m, t, v);
  if (normalSpeed_m_s > 0.0) {
    const Mat3 g = normalSpeed_m_s * identity + normal_m_s * normal_m_s.transpose() / normalSpeed_m_s;
    const double scale_kg_m = normalFactor_kg_m2 * length_m;
    result.byVelocity += scale_kg_m * g * (identity - t * t.transpose());
    result.byTangent -= scale_kg_m * g * (t * v.transpose() + along_m_s * identity);
  }
  const double axial_kg_m = axialFactor_kg_m2 * length_m;
  result.byVelocity += axial_kg_m * 2.0 * alongSpeed_m_s * t * t.transpose();
  result.byTangent += axial_kg_m * alongSpeed_m_s * (along_m_s * identity + 2.0 * t * v.transpose());
  return result;
}

}  // namespace buoysim
