#include "node_inertia.hpp"

#include <Eigen/Dense>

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

Vec3 nodeAcceleration_m_s2(const Model& model, const Kinematics& kin, int node, const Vec3& force_N) {
  if (!model.directionalMass[node]) return force_N * (1.0 / model.nodeMass_kg[node]);
  return nodeMassMatrix_kg(model, kin, node).ldlt().solve(force_N);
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
