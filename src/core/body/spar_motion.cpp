#include "core/body/spar_motion.hpp"

#include <Eigen/Dense>

namespace buoysim {

namespace {

Mat3 crossMatrix(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

Mat3 inertiaAboutCentre_kg_m2(const SparModel& spar, const Vec3& axis) {
  const Mat3 axial = axis * axis.transpose();
  return spar.transverseInertia_kg_m2 * (Mat3::Identity() - axial) + spar.axialInertia_kg_m2 * axial;
}

// M_rb + A + m_0 [I 0; 0 0] from the rigid body's own M_rb.
Mat6 equationsMass(const Mat6& rigid, const SparLoad& load, double lineNodeMass_kg) {
  Mat6 mass = rigid + load.addedMass;
  mass.topLeftCorner<3, 3>() += lineNodeMass_kg * Mat3::Identity();
  return mass;
}

}  // namespace

Mat6 sparRigidMass(const SparModel& spar, const SparPose& pose) {
  const Vec3 c = pose.offset_m(spar.centreOfMass_m);
  const double m = spar.mass_kg;
  const Mat3 inertia = inertiaAboutCentre_kg_m2(spar, pose.axis) +
                       m * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
  Mat6 mass;
  mass.topLeftCorner<3, 3>() = m * Mat3::Identity();
  mass.topRightCorner<3, 3>() = -m * crossMatrix(c);
  mass.bottomLeftCorner<3, 3>() = m * crossMatrix(c);
  mass.bottomRightCorner<3, 3>() = inertia;
  return mass;
}

SparAcceleration sparAcceleration(const SparModel& spar, const SparPose& pose, const SparLoad& load,
                                  const Vec3& lineForce_N, double lineNodeMass_kg) {
  const Mat6 rigid = sparRigidMass(spar, pose);
  const Mat6 mass = equationsMass(rigid, load, lineNodeMass_kg);
  const Vec3& omega = pose.angularVelocity_rad_s;
  const Vec3 c = pose.offset_m(spar.centreOfMass_m);
  Vec6 rhs = load.load;
  rhs.head<3>() += lineForce_N - spar.mass_kg * omega.cross(omega.cross(c));
  rhs.tail<3>() -= omega.cross(rigid.bottomRightCorner<3, 3>() * omega);
  const Vec6 alpha = mass.ldlt().solve(rhs);
  SparAcceleration result;
  result.padeye_m_s2 = alpha.head<3>();
  result.angular_rad_s2 = alpha.tail<3>();
  result.angles_rad_s2 = pose.rateMatrix.partialPivLu().solve(result.angular_rad_s2 - pose.rateBias_rad_s2);
  return result;
}

Eigen::Matrix<double, 6, 3> sparAccelerationByLinePull(const SparModel& spar, const SparPose& pose,
                                                       const SparLoad& load, double lineNodeMass_kg) {
  Eigen::Matrix<double, 6, 3> unit = Eigen::Matrix<double, 6, 3>::Zero();
  unit.topRows<3>() = Mat3::Identity();
  Eigen::Matrix<double, 6, 3> response = equationsMass(sparRigidMass(spar, pose), load, lineNodeMass_kg).ldlt().solve(unit);
  response.bottomRows<3>() = pose.rateMatrix.partialPivLu().solve(response.bottomRows<3>());
  return response;
}

double sparKineticEnergy_J(const SparModel& spar, const SparPose& pose) {
  Vec6 velocity;
  velocity << pose.padeyeVelocity_m_s, pose.angularVelocity_rad_s;
  return 0.5 * velocity.dot(sparRigidMass(spar, pose) * velocity);
}

}  // namespace buoysim
