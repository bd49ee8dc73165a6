#include "core/line/sinker_contact.hpp"

#include <cmath>

#include "core/line/seabed_contact.hpp"

namespace buoysim {

namespace {

// The shear spring's demand K_s (x_h - a) + c_s v_h (horizontal; z = 0): the force the bed
// must exert, reversed.
Vec3 shearDemand_N(const SinkerModel& sinker, const SinkerMemory& memory, const Vec3& position_m,
                   const Vec3& velocity_m_s) {
  return {sinker.contactStiffness_N_m * (position_m.x() - memory.holdX_m) + sinker.contactDamping_Ns_m * velocity_m_s.x(),
          sinker.contactStiffness_N_m * (position_m.y() - memory.holdY_m) + sinker.contactDamping_Ns_m * velocity_m_s.y(),
          0.0};
}

double penetration_m(const Model& model, const Vec3& position_m) { return position_m.z() - model.anchor_m.z(); }

}  // namespace

SinkerContact sinkerContact(const Model& model, const SinkerMemory& memory, const Vec3& position_m,
                            const Vec3& velocity_m_s, SinkerFriction friction) {
  const SinkerModel& sinker = model.sinker;
  SinkerContact contact;
  const SeabedNormal normal = seabedNormal(sinker.contactStiffness_N_m, sinker.contactDamping_Ns_m,
                                          penetration_m(model, position_m), velocity_m_s.z());
  contact.normal_N = normal.force_N;
  contact.normalByPenetration_N_m = normal.byPenetration_N_m;
  contact.normalByVelocity_Ns_m = normal.byVelocity_Ns_m;
  const Vec3 demand_N = shearDemand_N(sinker, memory, position_m, velocity_m_s);
  contact.shearDemand_N = demand_N.norm();
  if (contact.shearDemand_N > 0.0) contact.demandDirection = demand_N / contact.shearDemand_N;
  const double limit_N = sinker.friction * contact.normal_N;
  contact.sliding = contact.shearDemand_N > limit_N;
  const bool limited = friction == SinkerFriction::Limited && contact.sliding;
  Vec3 horizontal_N = -demand_N;
  if (limited) horizontal_N = contact.shearDemand_N > 0.0 ? Vec3(horizontal_N * (limit_N / contact.shearDemand_N))
                                                          : Vec3(Vec3::Zero());
  contact.force_N = {horizontal_N.x(), horizontal_N.y(), -contact.normal_N};
  return contact;
}

void addSinkerContact(const Model& model, const SinkerMemory& memory, SinkerFriction friction,
                      const Vec3& position_m, const Vec3& velocity_m_s, NodeForces& forces) {
  forces.add(model.sinkerNode(), sinkerContact(model, memory, position_m, velocity_m_s, friction).force_N);
}

// Holding: F_h = -D with D = K_s (x_h - a) + c_s v_h, so dF_h/dx_h = -K_s, dF_h/dv_h = -c_s.
// Sliding: F_h = -mu N u with u = D / |D|: dF_h = -mu u dN - (mu N / |D|)(I - u u^T) dD, where
// dN/dZ and dN/dv_Z from seabedNormal. Vertically dF_Z = -dN.
SinkerContactDerivatives sinkerContactDerivatives(const Model& model, const SinkerMemory& memory,
                                                  const Vec3& position_m, const Vec3& velocity_m_s,
                                                  SinkerFriction friction) {
  const SinkerModel& sinker = model.sinker;
  SinkerContactDerivatives result;
  const SinkerContact contact = sinkerContact(model, memory, position_m, velocity_m_s, friction);
  result.byPosition(2, 2) = -contact.normalByPenetration_N_m;
  result.byVelocity(2, 2) = -contact.normalByVelocity_Ns_m;
  Mat3 horizontal = Mat3::Zero();
  horizontal(0, 0) = horizontal(1, 1) = 1.0;
  if (friction == SinkerFriction::Unlimited || !contact.sliding) {
    result.byPosition.block<2, 2>(0, 0) -= sinker.contactStiffness_N_m * horizontal.block<2, 2>(0, 0);
    result.byVelocity.block<2, 2>(0, 0) -= sinker.contactDamping_Ns_m * horizontal.block<2, 2>(0, 0);
    return result;
  }
  if (!(contact.shearDemand_N > 0.0)) return result;
  const Vec3& u = contact.demandDirection;
  const Mat3 across = horizontal - u * u.transpose();
  const double perDemand = sinker.friction * contact.normal_N / contact.shearDemand_N;
  result.byPosition -= perDemand * sinker.contactStiffness_N_m * across;
  result.byVelocity -= perDemand * sinker.contactDamping_Ns_m * across;
  result.byPosition.col(2) -= sinker.friction * contact.normalByPenetration_N_m * u;
  result.byVelocity.col(2) -= sinker.friction * contact.normalByVelocity_Ns_m * u;
  return result;
}

SinkerMemory sinkerMemoryAfterStep(const Model& model, const SinkerMemory& memory, const Vec3& position_m,
                                   const Vec3& velocity_m_s) {
  return sinkerMemoryAfterStep(model, memory, position_m, velocity_m_s,
                               sinkerContact(model, memory, position_m, velocity_m_s, SinkerFriction::Limited));
}

SinkerMemory sinkerMemoryAfterStep(const Model& model, const SinkerMemory& memory, const Vec3& position_m,
                                   const Vec3& velocity_m_s, const SinkerContact& contact) {
  const SinkerModel& sinker = model.sinker;
  if (!contact.sliding) return memory;
  // Solve K_s (x_h - a') + c_s v_h = -F_h for the new hold point a': the demand becomes the
  // force the bed exerts, mu N along the old demand (0 when lifted off).
  const Vec3 force_N = contact.force_N;
  SinkerMemory next = memory;
  next.holdX_m = position_m.x() + (force_N.x() + sinker.contactDamping_Ns_m * velocity_m_s.x()) / sinker.contactStiffness_N_m;
  next.holdY_m = position_m.y() + (force_N.y() + sinker.contactDamping_Ns_m * velocity_m_s.y()) / sinker.contactStiffness_N_m;
  next.slid_m += std::hypot(next.holdX_m - memory.holdX_m, next.holdY_m - memory.holdY_m);
  return next;
}

}  // namespace buoysim
