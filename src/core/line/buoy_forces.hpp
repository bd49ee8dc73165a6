// The buoy at node 0: linear hydrostatics with a clamped draft and quadratic drag (eq. 25-28).
#pragma once

#include "core/line/kinematics.hpp"
#include "core/model/model.hpp"
#include "core/line/node_forces.hpp"

namespace buoysim {

// Draft s = Z_0 - Z_surface(X_0, Y_0, t), clamped to [0, H_b] (eq. 26).
double buoyDraft_m(const Model& model, const Ocean& ocean, const Vec3& position_m, double t_s);

// Weight, buoyancy and drag of a buoy at `position` moving at `velocity` in water moving at
// `waterVelocity`: the force on node 0 from the buoy itself (eq. 25-28).
struct BuoyLoad {
  Vec3 force_N = Vec3::Zero();
  double draft_m = 0.0;
};
BuoyLoad buoyLoad(const Model& model, const Ocean& ocean, double t_s, const Vec3& position_m,
                  const Vec3& velocity_m_s, const Vec3& waterVelocity_m_s);

// The derivatives of buoyLoad's force by the buoy's position and velocity. The draft changes
// with Z only while 0 < s < H_b; the slope of the free surface under the buoy (k a ~ 0.04 for
// the paper's waves) is neglected, as is the water velocity's change with position.
struct BuoyLoadDerivatives {
  Mat3 byPosition = Mat3::Zero();  // N/m
  Mat3 byVelocity = Mat3::Zero();  // kg/s
};
BuoyLoadDerivatives buoyLoadDerivatives(const Model& model, const Ocean& ocean, double t_s, const Vec3& position_m,
                                        const Vec3& velocity_m_s, const Vec3& waterVelocity_m_s);

// The wind's load on the point buoy's dry side (issue 21): 1/2 rho_air C_X D_b (H_b - s) |W| W,
// W the horizontal wind at the dry part's centre relative to the buoy; zero without wind.
Vec3 buoyWindForce_N(const Model& model, const Vec3& position_m, const Vec3& velocity_m_s, double draft_m);

// reads: kin (node 0 position/velocity, water velocity there); adds to node 0: buoy weight
// m_b g, buoyancy -B_Z s and drag. Returns the draft.
double addBuoyForces(const Model& model, const Ocean& ocean, double t_s, const Kinematics& kin, NodeForces& forces);

}  // namespace buoysim
