#include "core/line/jacobian.hpp"

#include <Eigen/Core>

#include "core/line/buoy_forces.hpp"
#include "core/line/drag.hpp"
#include "core/line/dynamics.hpp"
#include "core/line/seabed_contact.hpp"
#include "core/line/node_inertia.hpp"
#include "core/line/tension_law.hpp"
#include "core/model/state.hpp"

namespace buoysim {

namespace {

// Tension T t on node e and -T t on node e+1 (eq. 1-2). With d = x_{e+1} - x_e, t = d / L and
// P = I - t t^T: dt/dx_{e+1} = P / L, d(strain)/dx_{e+1} = t^T / L0, and the strain rate
// t.(v_{e+1} - v_e) / L0 (eq. 14) changes by (P dv)^T / (L L0) and by t^T / L0 along v_{e+1}.
// While the element carries T = T_K + C_D strain rate > 0:
//   d(T t)/dx_{e+1} = t (T_K' t^T / L0 + C_D (P dv)^T / (L L0)) + T P / L,
//   d(T t)/dv_{e+1} = C_D t t^T / L0,
// and the negatives by node e (T_K' = 0 for a slack element whose damping acts: DampingActs::
// Always). An element with T = 0 (slack under the paper's law, or clipped) has none.
void addTensionDerivatives(const Model& model, const Kinematics& kin, std::span<const double> maxStrain,
                           std::span<const double> tension_N, ForceJacobian& jacobian) {
  const int n = model.elementCount();
  for (int e = 0; e < n; ++e) {
    const double length_m = kin.length_m[e];
    if (!(tension_N[e] > 0.0) || !(length_m > 0.0)) continue;
    const ElementLaw element = elementLaw(model, e);
    const double slope_N = stiffnessSlope_N(element, kin.strain[e], maxStrain[e]);
    const double restLength_m = model.restLength_m[e];
    const double damping_Ns = model.damping_Ns[e];
    const Vec3& t = kin.tangent[e];
    const Mat3 projection = Mat3::Identity() - t * t.transpose();
    const Vec3 normalRate = projection * (kin.velocity_m_s[e + 1] - kin.velocity_m_s[e]);
    const Mat3 byPosition = t * (slope_N / restLength_m * t.transpose() +
                                 damping_Ns / (length_m * restLength_m) * normalRate.transpose()) +
                            (tension_N[e] / length_m) * projection;
    const Mat3 byVelocity = (damping_Ns / restLength_m) * t * t.transpose();
    jacobian.add(e, e + 1, byPosition, byVelocity);
    jacobian.add(e, e, -byPosition, -byVelocity);
    jacobian.add(e + 1, e + 1, -byPosition, -byVelocity);
    jacobian.add(e + 1, e, byPosition, byVelocity);
  }
}

// Half of each element's drag D(L, t, V) on each of its nodes (eq. 19-20), V the mean relative
// velocity of its ends: dD/dx_{e+1} = dD/dt P / L + D t^T / L = -dD/dx_e, dD/dv_e = dD/dv_{e+1}
// = -dD/dV / 2.
void addElementDragDerivatives(const Model& model, const Kinematics& kin, ForceJacobian& jacobian) {
  const int n = model.elementCount();
  for (int e = 0; e < n; ++e) {
    const double length_m = kin.length_m[e];
    if (!(length_m > 0.0) || (model.dragFactor_kg_m2[e] == 0.0 && model.axialDragFactor_kg_m2[e] == 0.0)) continue;
    const Vec3& t = kin.tangent[e];
    const ElementDragDerivatives drag = lineElementDragDerivatives(model, kin, e);
    const Mat3 projection = Mat3::Identity() - t * t.transpose();
    const Mat3 halfByLower = 0.5 / length_m * (drag.byTangent * projection + drag.drag_N * t.transpose());
    const Mat3 halfByVelocity = -0.25 * drag.byVelocity;
    for (int node : {e, e + 1}) {
      jacobian.add(node, e + 1, halfByLower, halfByVelocity);
      jacobian.add(node, e, -halfByLower, halfByVelocity);
    }
  }
}

// Clump (and sinker) drag, the buoy (node 0) and seabed contact act on one node each; the
// sinker's contact, which needs its friction history, is added by Dynamics::jacobian.
void addNodeDerivatives(const Model& model, const Ocean& ocean, double t_s, const Kinematics& kin,
                        ForceJacobian& jacobian) {
  const int n = model.elementCount();
  const Mat3 none = Mat3::Zero();
  for (int i = 0; i < model.freeNodeCount(); ++i)
    if (model.clumpDragFactor_kg_m[i] != 0.0)
      jacobian.add(i, i, none,
                   clumpDragByNodeVelocity(model.clumpDragFactor_kg_m[i],
                                           kin.waterVelocity_m_s[i] - kin.velocity_m_s[i]));
  for (int i = 0; i < n; ++i) {
    const SeabedContactDerivatives seabed =
        seabedContactDerivatives(model, i, kin.position_m[i], kin.velocity_m_s[i]);
    jacobian.add(i, i, seabed.byPosition, seabed.byVelocity);
  }
  // No buoy (node 0's rows are inert), or a spar's, whose rows are its own (spar_jacobian.hpp).
  if (model.prescribedTop() || model.hasSpar) return;
  const BuoyLoadDerivatives buoy =
      buoyLoadDerivatives(model, ocean, t_s, kin.position_m[0], kin.velocity_m_s[0], kin.waterVelocity_m_s[0]);
  jacobian.add(0, 0, buoy.byPosition, buoy.byVelocity);
}

}  // namespace

void ForceJacobian::resize(int freeNodes, int firstFreeNode) {
  firstFree = firstFreeNode;
  byPosition.assign(static_cast<size_t>(3 * freeNodes), Mat3::Zero());
  byVelocity.assign(static_cast<size_t>(3 * freeNodes), Mat3::Zero());
}

void ForceJacobian::setZero() {
  for (Mat3& block : byPosition) block.setZero();
  for (Mat3& block : byVelocity) block.setZero();
}

void ForceJacobian::add(int i, int j, const Mat3& byPosition_N_m, const Mat3& byVelocity_kg_s) {
  const int freeNodes = static_cast<int>(byPosition.size()) / 3;
  if (i >= freeNodes || j >= freeNodes) return;  // the anchor is fixed
  if (i < firstFree || j < firstFree) return;    // so is a prescribed top (its motion is given)
  const auto index = static_cast<size_t>(3 * i + (j - i + 1));
  byPosition[index] += byPosition_N_m;
  byVelocity[index] += byVelocity_kg_s;
}

void computeForceJacobian(const Model& model, const Ocean& ocean, double t_s, const Kinematics& kin,
                          std::span<const double> maxStrain, std::span<const double> tension_N,
                          ForceJacobian& jacobian) {
  jacobian.setZero();
  addTensionDerivatives(model, kin, maxStrain, tension_N, jacobian);
  addElementDragDerivatives(model, kin, jacobian);
  addNodeDerivatives(model, ocean, t_s, kin, jacobian);
}

void writeAccelerationJacobian(const Model& model, const Kinematics& kin, const ForceJacobian& forces,
                               KinematicMatrix& matrix) {
  using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
  const int n = model.freeNodeCount();
  // A spar's head block comes first (block 0), node i in block i + 1; its padeye's rows are its own.
  const int block0 = model.lineStateOffset() / StateLayout::kPerNode;
  for (int i = model.hasSpar ? 1 : model.firstFreeNode(); i < n; ++i) {
    const bool directional = model.directionalMass[i] != 0;
    const Mat3 inverseMass = directional ? inverseNodeMass_1_kg(model, kin, i) : Mat3::Identity();
    const double inverseScalarMass = model.inverseNodeMass_1_kg[i];
    for (int o = 0; o < KinematicMatrix::kNeighbours; ++o) {
      const int j = i - 1 + o;
      if (j < model.firstFreeNode() || j >= n) continue;
      const std::size_t block = static_cast<std::size_t>(3 * i + o);
      if (directional) {
        Eigen::Map<RowMajor3>(matrix.vq(block0 + i, o)) = inverseMass * forces.byPosition[block];
        Eigen::Map<RowMajor3>(matrix.vv(block0 + i, o)) = inverseMass * forces.byVelocity[block];
      } else {
        Eigen::Map<RowMajor3>(matrix.vq(block0 + i, o)) = inverseScalarMass * forces.byPosition[block];
        Eigen::Map<RowMajor3>(matrix.vv(block0 + i, o)) = inverseScalarMass * forces.byVelocity[block];
      }
    }
  }
}

}  // namespace buoysim
