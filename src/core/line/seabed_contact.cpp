#include "core/line/seabed_contact.hpp"

#include <algorithm>

namespace buoysim {

void addSeabedContact(const Model& model, const Kinematics& kin, NodeForces& forces) {
  const double depth_m = model.anchor_m.z();
  const int n = model.elementCount();
  for (int i = 0; i < n; ++i) {
    const double penetration_m = kin.position_m[i].z() - depth_m;
    if (!(penetration_m > 0.0)) continue;
    const Vec3& v = kin.velocity_m_s[i];
    const double normal_N =
        seabedNormalForce_N(model.seabedStiffness_N_m[i], model.seabedDamping_Ns_m[i], penetration_m, v.z());
    Vec3& force_N = forces.force_N[i];
    force_N.z() -= normal_N;
    if (model.seabedFriction == 0.0) continue;
    const double slidingSpeed_m_s = std::max(horizontalLength(v), model.seabedFrictionVelocity_m_s);
    const double factor = model.seabedFriction * normal_N / slidingSpeed_m_s;
    force_N.x() -= factor * v.x();
    force_N.y() -= factor * v.y();
  }
}

// d(-N)/dZ and d(-N)/dv_Z from seabedNormal; the friction -mu N v_h / max(|v_h|, v_c) changes
// with N (so with Z and v_Z) and with v_h: -(mu N / speed)(I - v_h v_h^T / |v_h|^2) above v_c,
// -(mu N / v_c) I below.
SeabedContactDerivatives seabedContactDerivatives(const Model& model, int node, const Vec3& position_m,
                                                  const Vec3& velocity_m_s) {
  SeabedContactDerivatives result;
  const double penetration_m = position_m.z() - model.anchor_m.z();
  if (!(penetration_m > 0.0)) return result;
  const Vec3& v = velocity_m_s;
  const SeabedNormal normal =
      seabedNormal(model.seabedStiffness_N_m[node], model.seabedDamping_Ns_m[node], penetration_m, v.z());
  result.byPosition(2, 2) = -normal.byPenetration_N_m;
  result.byVelocity(2, 2) = -normal.byVelocity_Ns_m;
  if (model.seabedFriction == 0.0) return result;
  const double horizontalSpeed_m_s = horizontalLength(v);
  const double slidingSpeed_m_s = std::max(horizontalSpeed_m_s, model.seabedFrictionVelocity_m_s);
  const double frictionPerSpeed = model.seabedFriction * normal.byPenetration_N_m / slidingSpeed_m_s;  // per metre
  // mu N / speed, with N = dN/dp p + dN/dv_Z v_Z (exact in each branch of seabedNormal).
  double factor = frictionPerSpeed * penetration_m;
  result.byPosition(0, 2) = -frictionPerSpeed * v.x();
  result.byPosition(1, 2) = -frictionPerSpeed * v.y();
  if (normal.byVelocity_Ns_m != 0.0) {
    const double dampingPerSpeed = model.seabedFriction * normal.byVelocity_Ns_m / slidingSpeed_m_s;  // per (m/s)
    factor += dampingPerSpeed * v.z();
    result.byVelocity(0, 2) = -dampingPerSpeed * v.x();
    result.byVelocity(1, 2) = -dampingPerSpeed * v.y();
  }
  result.byVelocity(0, 0) = result.byVelocity(1, 1) = -factor;
  if (horizontalSpeed_m_s > model.seabedFrictionVelocity_m_s) {
    const double speedSquared = horizontalSpeed_m_s * horizontalSpeed_m_s;
    result.byVelocity(0, 0) += factor * v.x() * v.x() / speedSquared;
    result.byVelocity(0, 1) += factor * v.x() * v.y() / speedSquared;
    result.byVelocity(1, 0) += factor * v.y() * v.x() / speedSquared;
    result.byVelocity(1, 1) += factor * v.y() * v.y() / speedSquared;
  }
  return result;
}

}  // namespace buoysim
