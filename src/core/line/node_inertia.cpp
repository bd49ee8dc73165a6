#include "core/line/node_inertia.hpp"

namespace buoysim {

Mat3 nodeMassMatrix_kg(const Model& model, const Kinematics& kin, int node) {
  Mat3 mass = model.nodeMass_kg[node] * Mat3::Identity();
  const int n = model.elementCount();
  for (int e : {node - 1, node}) {
    if (e < 0 || e >= n || model.axialAddedMassExcess_kg[e] == 0.0) continue;
    mass += 0.5 * model.axialAddedMassExcess_kg[e] * kin.tangent[e] * kin.tangent[e].transpose();
  }
  return mass;
}

// M = m I + sum_e c_e t_e t_e^T inverted by Sherman-Morrison, one element's share at a time:
// (A + c t t^T)^-1 b = A^-1 b - c (A^-1 t)(t^T A^-1 b) / (1 + c t^T A^-1 t), A^-1 of the shares before.
Vec3 applyInverseMass(const Model& model, const Kinematics& kin, int node, const Vec3& force_N) {
  const double inverseMass = model.inverseNodeMass_1_kg[node];
  const int n = model.elementCount();
  const int before = node - 1;
  const bool hasBefore = before >= 0 && model.axialAddedMassExcess_kg[before] != 0.0;
  const bool hasAfter = node < n && model.axialAddedMassExcess_kg[node] != 0.0;
  // A^-1 after the first share, applied to b: (1/m)(b - c t (t.b) / (m + c)).
  const auto firstShare = [&](const Vec3& b) -> Vec3 {
    if (!hasBefore) return inverseMass * b;
    const double c = 0.5 * model.axialAddedMassExcess_kg[before];
    const Vec3& t = kin.tangent[before];
    return inverseMass * (b - (c * t.dot(b) / (model.nodeMass_kg[node] + c)) * t);
  };
  const Vec3 x = firstShare(force_N);
  if (!hasAfter) return x;
  const double c = 0.5 * model.axialAddedMassExcess_kg[node];
  const Vec3& t = kin.tangent[node];
  const Vec3 u = firstShare(t);
  return x - (c * t.dot(x) / (1.0 + c * t.dot(u))) * u;
}

Vec3 nodeAcceleration_m_s2(const Model& model, const Kinematics& kin, int node, const Vec3& force_N) {
  if (!model.directionalMass[node]) return force_N * model.inverseNodeMass_1_kg[node];
  return applyInverseMass(model, kin, node, force_N);
}

Mat3 inverseNodeMass_1_kg(const Model& model, const Kinematics& kin, int node) {
  Mat3 inverse;
  for (int c = 0; c < 3; ++c) inverse.col(c) = applyInverseMass(model, kin, node, Mat3::Identity().col(c));
  return inverse;
}

void addDirectionalInertiaDerivatives(const Model& model, const Kinematics& kin,
                                      std::span<const Vec3> acceleration_m_s2, ForceJacobian& jacobian) {
  const int n = model.elementCount();
  for (int e = 0; e < n; ++e) {
    const double excess_kg = model.axialAddedMassExcess_kg[e];
    const double length_m = kin.length_m[e];
    if (excess_kg == 0.0 || !(length_m > 0.0)) continue;
    const Vec3& t = kin.tangent[e];
    const Mat3 projection = Mat3::Identity() - t * t.transpose();
    for (int node : {e, e + 1}) {
      const Vec3& a = acceleration_m_s2[node];
      const Mat3 byLower = -0.5 * excess_kg / length_m * (t * a.transpose() + t.dot(a) * Mat3::Identity()) * projection;
      jacobian.add(node, e + 1, byLower, Mat3::Zero());
      jacobian.add(node, e, -byLower, Mat3::Zero());
    }
  }
}

}  // namespace buoysim
