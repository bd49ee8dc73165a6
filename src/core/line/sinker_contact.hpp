// The sinker's contact with the seabed (issue 25): a block at node n pressed onto the bed by
// its submerged weight, held by friction until the line's pull reaches mu N, then dragged.
//
// Normal: N = K p + c max(v_Z, 0) for a penetration p = Z - h > 0 (the line nodes' law,
// seabed_contact.hpp, with the block's own K and c); N = 0 when the line lifts it off.
// Friction: the elastic-perfectly-plastic law of OrcaFlex's seabed friction. The bed holds the
// base by a shear spring from a hold point a: F_h = -(K_s (x_h - a) + c_s v_h), limited to
// |F_h| <= mu N. While the limit is reached the block slides: after each accepted step the
// hold point follows it so that the spring carries exactly mu N (the force at that state is
// unchanged, as the integrator requires of history). Unlike the regularised law of the line
// nodes, whose friction only acts through speed, a block under a pull below mu N does not
// creep: it stands at an elastic offset |F_h| / K_s and its drag distance stays 0.
#pragma once

#include "core/line/node_forces.hpp"
#include "core/model/model.hpp"
#include "core/model/state.hpp"
#include "core/vec3.hpp"

namespace buoysim {

// Whether friction is limited to mu N (dynamics) or not (statics: the pull the bed would
// have to carry, compared with mu N afterwards).
enum class SinkerFriction { Limited, Unlimited };

struct SinkerContact {
  double normal_N = 0.0;           // N >= 0
  double normalByPenetration_N_m = 0.0;  // dN/dZ
  double normalByVelocity_Ns_m = 0.0;    // dN/dv_Z
  Vec3 force_N = Vec3::Zero();     // the bed's force on the block: (F_h, -N), Z down
  double shearDemand_N = 0.0;      // |K_s (x_h - a) + c_s v_h|: what the spring asks of friction
  Vec3 demandDirection = Vec3::Zero();  // that demand's unit vector (0 without one)
  bool sliding = false;            // the demand exceeds mu N (or the block is lifted off)
};

SinkerContact sinkerContact(const Model& model, const SinkerMemory& memory, const Vec3& position_m,
                            const Vec3& velocity_m_s, SinkerFriction friction);

// adds: the bed's force on the sinker node (its weight and drag are the node's like a clump's).
void addSinkerContact(const Model& model, const SinkerMemory& memory, SinkerFriction friction,
                      const Vec3& position_m, const Vec3& velocity_m_s, NodeForces& forces);

// The derivatives of the bed's force on the block by its position and velocity.
struct SinkerContactDerivatives {
  Mat3 byPosition = Mat3::Zero();  // N/m
  Mat3 byVelocity = Mat3::Zero();  // kg/s
};
SinkerContactDerivatives sinkerContactDerivatives(const Model& model, const SinkerMemory& memory,
                                                  const Vec3& position_m, const Vec3& velocity_m_s,
                                                  SinkerFriction friction);

// The memory after an accepted step ending at this state: the hold point moved so that the
// spring's demand is exactly mu N when it was above, and the move added to the drag distance.
SinkerMemory sinkerMemoryAfterStep(const Model& model, const SinkerMemory& memory, const Vec3& position_m,
                                   const Vec3& velocity_m_s);
// The same from the limited contact already evaluated at that state.
SinkerMemory sinkerMemoryAfterStep(const Model& model, const SinkerMemory& memory, const Vec3& position_m,
                                   const Vec3& velocity_m_s, const SinkerContact& contact);

}  // namespace buoysim
